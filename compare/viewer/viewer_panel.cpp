#include "compare/viewer/viewer_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "common/path_ids.h"

#include <cfloat>
#include <cstdio>

#include "common/march/method_names.h"

namespace isotrace::viewer {
namespace {

const ImVec4 kErrorColour{1.0f, 0.45f, 0.35f, 1.0f};
const ImVec4 kNoteColour{1.0f, 0.8f, 0.3f, 1.0f};

// A combo over `names`; true when the choice changed.
bool name_combo(const char* label, std::string& value,
                const std::vector<std::pair<std::string, std::string>>& names) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const auto& [name, why] : names) {
      ImGui::BeginDisabled(!why.empty());
      const std::string text = why.empty() ? name : name + " (" + why + ")";
      if (ImGui::Selectable(text.c_str(), value == name) && value != name) {
        value = name;
        changed = true;
      }
      ImGui::EndDisabled();
    }
    ImGui::EndCombo();
  }
  return changed;
}

std::vector<std::pair<std::string, std::string>> available(const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& n : names) out.emplace_back(n, "");
  return out;
}

bool mode_controls(PanelControls& c) {
  int mode = int(c.mode);
  bool changed = false;
  for (ViewMode m : {ViewMode::side_by_side, ViewMode::left_only, ViewMode::right_only,
                     ViewMode::difference, ViewMode::hit_mask}) {
    changed |= ImGui::RadioButton(std::string(name_of(m)).c_str(), &mode, int(m));
    if (m != ViewMode::hit_mask && m != ViewMode::right_only) ImGui::SameLine();
  }
  c.mode = ViewMode(mode);
  if (c.mode == ViewMode::difference) {
    int kind = int(c.difference);
    changed |= ImGui::RadioButton("colour", &kind, int(DifferenceKind::colour));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("depth |dZ|", &kind, int(DifferenceKind::depth));
    c.difference = DifferenceKind(kind);
  }
  return changed;
}

// Wrapped at the panel's edge: notes and errors are often longer than a line.
void coloured_text(const ImVec4& colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void side_lines(const char* which, const PanelSide& side) {
  ImGui::Text("%s: %s", which, side.name.c_str());
  ImGui::TextWrapped("  on %s", side.device.c_str());
  ImGui::TextWrapped("  via %s", side.route.c_str());
  if (!side.note.empty()) coloured_text(kNoteColour, side.note);
  if (!side.error.empty()) coloured_text(kErrorColour, side.error);
}

void time_graph(const char* id, const PanelSide& side) {
  if (!side.times) return;
  const stats::Distribution d = side.times->summary();
  if (d.n == 0) {
    ImGui::Text("%s: no frames timed yet", side.name.c_str());
  } else {
    ImGui::Text("%s: median %.3f ms, std %.3f ms (n = %zu)", side.name.c_str(), d.p50, d.std, d.n);
  }
  const std::vector<float> values = side.times->plot_values();
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%s", side.clock.c_str());
  // The width in pixels: ImGui 1.86's PlotLines takes its size as given (a negative width,
  // "to the right edge" elsewhere, draws nothing there).
  ImGui::PlotLines(id, values.data(), int(values.size()), 0, overlay, 0.0f, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, 56.0f));
}

void march_controls(PanelControls& c, PanelActions& a) {
  std::string test(name_of(c.march.test)), refine(name_of(c.march.refine));
  if (name_combo("interval test", test, available(interval_test_names()))) {
    c.march.test = *parse_interval_test(test);
    a.march_changed = true;
  }
  if (name_combo("refiner", refine, available(refiner_names()))) {
    c.march.refine = *parse_refiner(refine);
    a.march_changed = true;
  }
  // Step and tolerance are compiled into the GLSL: applied when the field is let go (or on
  // Enter), not on every keystroke.
  ImGui::InputDouble("step", &c.march.step, 0.0, 0.0, "%.4g");
  a.march_changed |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::InputDouble("tolerance", &c.march.tolerance, 0.0, 0.0, "%.3e");
  a.march_changed |= ImGui::IsItemDeactivatedAfterEdit();
}

void param_sliders(const ViewModel& model, PanelActions& a) {
  const Plan& plan = model.plan();
  for (size_t i = 0; i < plan.params.size(); ++i) {
    const SliderRange r = slider_range(model.initial_params()[i].value);
    float value = float(plan.params[i].value);
    if (ImGui::SliderFloat(plan.params[i].name.c_str(), &value, r.lo, r.hi, "%.4f"))
      a.params_moved.emplace_back(i, double(value));
  }
}

void expression_fields(const ViewModel& model, PanelControls& c, PanelActions& a) {
  for (size_t k : model.implicit_surfaces()) {
    ImGui::TextUnformatted(model.plan().surfaces[k].surface.name.c_str());
    ImGui::PushItemWidth(-1.0f);
    const std::string id = "##f" + std::to_string(k);
    if (ImGui::InputText(id.c_str(), &c.expressions[k], ImGuiInputTextFlags_EnterReturnsTrue))
      a.expression_entered = k;
    ImGui::PopItemWidth();
  }
}

void figures(const FrameDiff& d) {
  if (d.colour_identical())
    ImGui::Text("colour identical");
  else
    ImGui::Text("RGB PSNR %.2f dB, max |d| %.4f", d.psnr_db, d.rgb_max_abs);
  ImGui::Text("hit mismatches %zu (%.3f %%)", d.hit_mismatches, 100.0 * d.hit_mismatch_share);
  if (d.abs_dz.n > 0) ImGui::Text("|dZ| median %.2e, max %.2e", d.abs_dz.p50, d.abs_dz.max);
}

}  // namespace

PanelActions draw_panel(const Rect& rect, const ViewModel& model, PanelControls& c,
                        const PanelInfo& info) {
  PanelActions a;
  ImGui::SetNextWindowPos(ImVec2(float(rect.x), float(rect.y)));
  ImGui::SetNextWindowSize(ImVec2(float(rect.w), float(rect.h)));
  ImGui::Begin("isotrace view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextWrapped("%s", info.scene.c_str());
  ImGui::Text("pictures %d x %d", info.picture_width, info.picture_height);
  a.picture_changed |= mode_controls(c);
  std::string right = c.right;
  if (name_combo("right", right, info.right_choices)) {
    c.right = right;
    a.right_changed = true;
  }
  side_lines("left", info.left);
  side_lines("right", info.right);
  if (info.figures) figures(*info.figures);
  a.picture_changed |= ImGui::SliderFloat("render scale", &c.render_scale, 0.125f, 1.0f, "%.3f");
  a.picture_changed |= ImGui::Checkbox("highlight invalid roots", &c.highlight_invalid);
  ImGui::BeginDisabled(info.right.name != path_name(PathId::cuda));
  int math = int(c.cuda_math);
  if (ImGui::Combo("cuda math", &math, "precise\0fmad\0fast\0")) {
    c.cuda_math = codegen::CudaMath(math);
    a.right_changed = true;
  }
  ImGui::EndDisabled();

  if (ImGui::CollapsingHeader("march", ImGuiTreeNodeFlags_DefaultOpen)) march_controls(c, a);
  if (!model.plan().params.empty() &&
      ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen))
    param_sliders(model, a);
  if (ImGui::CollapsingHeader("expressions (Enter rebuilds)", ImGuiTreeNodeFlags_DefaultOpen))
    expression_fields(model, c, a);
  // Not wrapped: the message shows the expression with a caret under the column, and the
  // default font is monospaced, so the caret stays under its character.
  if (!info.build_error.empty()) ImGui::TextColored(kErrorColour, "%s", info.build_error.c_str());

  if (ImGui::CollapsingHeader("frame times", ImGuiTreeNodeFlags_DefaultOpen)) {
    a.measure_changed = ImGui::Checkbox("measure (render continuously)", &c.measure);
    time_graph("##left times", info.left);
    time_graph("##right times", info.right);
  }
  ImGui::End();
  return a;
}

}  // namespace isotrace::viewer
