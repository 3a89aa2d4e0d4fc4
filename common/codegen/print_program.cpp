// print_program: a GpuProgram as source text, in the order both languages need (data, the
// surfaces' functions, the dispatch, the marcher, the entry point). Everything that differs
// between GLSL and CUDA is a row of the target's Dialect (common/codegen/emit.h).
#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

#include "common/codegen/channel_outputs.h"
#include "common/codegen/dialect_table.h"
#include "common/codegen/emit.h"
#include "common/codegen/program.h"
#include "common/codegen/program_data.h"
#include "common/codegen/templates.h"
#include "common/error.h"
#include "common/expr/text.h"
#include "common/march/method_names.h"
#include "common/path_ids.h"

namespace isotrace::codegen {
namespace {

const Dialect& dialect_of(Target target, Precision precision) {
  return target == Target::cuda_kernel ? cuda_dialect(precision) : glsl_dialect(precision);
}

std::string what_target_is(Target target) {
  std::string path = "?";
  for (const PathInfo& info : path_infos())
    if (info.emitter == target) path = std::string(info.name);
  switch (target) {
    case Target::glsl_fragment:
      return "path " + path + " (GLSL fragment shader over a full-screen triangle)";
    case Target::glsl_compute:
      return "path " + path + " (GLSL compute shader)";
    case Target::cuda_kernel:
      return "path " + path + " (CUDA kernel, compiled by NVRTC at run time)";
  }
  return path;
}

// A template appended with each line "// @splice NAME" replaced by the named text (which may
// be empty: the program then has no trace of what the plan does not need), and each block
// from a line "// @splice-begin NAME" to a line "// @splice-end NAME" replaced by the named
// text where there is one, else by the lines between the two markers: the marker lines
// themselves never reach the program, so a template that gains one prints what it printed.
struct Splice {
  std::string_view name;
  std::string text;
  std::string origin;
};

void append_template(ProgramText& out, const std::string& name,
                     const std::vector<Splice>& splices = {}) {
  const std::string_view text = template_text(name);
  constexpr std::string_view kMarker = "// @splice";
  size_t done = 0;
  std::string_view open_block;  // the block being replaced, while inside one
  for (size_t at = text.find(kMarker); at != std::string_view::npos;
       at = text.find(kMarker, at + 1)) {
    const size_t newline = text.rfind('\n', at);
    const size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    size_t line_end = text.find('\n', at);
    if (line_end == std::string_view::npos) line_end = text.size();
    std::string_view marker = text.substr(at + kMarker.size(), line_end - at - kMarker.size());
    const bool begin = marker.starts_with("-begin "), end = marker.starts_with("-end ");
    if (!begin && !end && !marker.starts_with(" ")) continue;  // not a marker
    marker.remove_prefix(begin ? 7 : end ? 5 : 1);
    const auto spliced = [&] {
      bool any = false;
      for (const Splice& s : splices)
        if (s.name == marker) {
          out.append(s.text, s.origin);
          any = true;
        }
      return any;
    };
    if (open_block.empty()) out.append(text.substr(done, line_start - done), name);
    if (end) {
      if (marker != open_block && !open_block.empty())
        throw std::logic_error(name + ": splice block " + std::string(open_block) + " ends with " +
                               std::string(marker));
      open_block = {};
    } else if (begin) {
      if (spliced()) open_block = marker;
    } else {
      spliced();
    }
    done = line_end + 1;
  }
  if (done < text.size()) out.append(text.substr(done), name);
}

// A data type's name in `d`. The data's reals are of the dialect's precision (program_data.h),
// so a double leaf is its scalar, as a float one is in a float program.
std::string type_name_in(const Dialect& d, const DataType& t) {
  switch (t.kind) {
    case DataType::Kind::f32:
    case DataType::Kind::f64:
      return d.scalar;
    case DataType::Kind::i32:
      return d.integer;
    case DataType::Kind::vec3:
    case DataType::Kind::dvec3:
      return d.vec3;
    case DataType::Kind::record:
      return t.core_record ? substitute(d.core_record_type, "name", t.name) : t.name;
    case DataType::Kind::array:
      return type_name_in(d, *t.element);
  }
  return "?";
}

// One member's declaration in `d`: "TYPE NAME;" or "TYPE NAME[N];" for an array.
std::string member_in(const Dialect& d, const DataField& f) {
  // Appended, not concatenated: GCC 12's -Wrestrict misreads an inlined operator+ chain here.
  std::string s = type_name_in(d, *f.type);
  s += ' ';
  s += f.name;
  if (f.type->kind == DataType::Kind::array) {
    s += '[';
    s += std::to_string(f.type->count);
    s += ']';
  }
  s += ';';
  return s;
}

// Record declarations in `d`, each after the records it holds; `done` names those declared.
void declare_records_in(const Dialect& d, const DataType& t, std::set<std::string>& done,
                        std::string& out) {
  if (t.kind == DataType::Kind::array) return declare_records_in(d, *t.element, done, out);
  if (t.kind != DataType::Kind::record || done.count(t.name)) return;
  if (t.core_record && !d.declares_core_records) return;
  for (const DataField& f : t.fields) declare_records_in(d, *f.type, done, out);
  done.insert(t.name);
  out += "struct " + type_name_in(d, t) + " {\n";
  for (const DataField& f : t.fields) {
    out += "  " + member_in(d, f);
    if (!f.comment.empty()) out += "  // " + f.comment;
    out += "\n";
  }
  out += "};\n";
}

class Printer {
 public:
  explicit Printer(const GpuProgram& p)
      : p_(p), d_(dialect_of(p.options.target, p.options.precision)) {}

  ProgramText print() {
    refuse_what_the_precision_lacks();
    header();
    if (!d_.core_preamble.empty()) out_.append(std::string("\n").append(core_preamble()), "core");
    if (p_.core.extra_rays && !d_.extra_rays_preamble.empty())
      out_.append(
          substitute(d_.extra_rays_preamble, "bounce_depth", std::to_string(p_.core.bounce_depth)),
          "extra rays");
    data();
    core_before_surfaces();
    surfaces();
    dispatch();
    core_after_dispatch();
    entry();
    return std::move(out_);
  }

 private:
  bool runtime() const { return p_.options.specialize == Specialization::runtime; }

  // A dialect whose core has some interval tests in float only refuses the others in double,
  // naming the test and the path, before printing anything.
  void refuse_what_the_precision_lacks() const {
    if (p_.options.precision != Precision::f64 || d_.double_tests.empty()) return;
    const std::string test(isotrace::name_of(p_.core.test));
    if (std::find(d_.double_tests.begin(), d_.double_tests.end(), test) != d_.double_tests.end())
      return;
    throw Error("test " + test + " under --precision double on " +
                    what_target_is(p_.options.target) + ": " + d_.double_tests_reason,
                {p_.scene_path, 0, 0}, "march.test");
  }

  void header() {
    std::string h = d_.prologue;
    h += "// Generated by isotrace for scene \"" + one_line(p_.scene_name) + "\"";
    if (!p_.scene_path.empty()) h += " (" + one_line(p_.scene_path) + ")";
    h += ",\n// " + what_target_is(p_.options.target) + ".\n";
    h += "// Printed from the plan's program description (common/codegen/program.h) by the " +
         d_.name + " dialect;\n// the marcher it splices in is " +
         (d_.declares_core_records ? std::string("common/march/glsl/*.glsl, the twin of")
                                   : std::string("compiled from")) +
         " common/march/*.h.\n//\n";
    // Only a set other than full says so: a full program's header is what it always was.
    if (p_.options.channels != ChannelSet::full)
      h += "// Channels: " + std::string(isotrace::name_of(p_.options.channels)) +
           " (--channels; common/image/channel_set.h): the entry point writes those alone.\n";
    if (p_.options.count_samples_only)
      h += "// Counting: the steps output counts the interval test's samples alone, not the\n"
           "// refiner's or the test's other evaluations (the floor's counting frame,\n"
           "// compare/harness/counted_work.h).\n"
           "#define ISOTRACE_COUNT_SAMPLES_ONLY 1\n";
    if (p_.options.precision == Precision::f64)
      h += "// Precision: double (--precision double): the data, the surfaces' functions, their\n"
           "// literals and the march are in double; the frame's channels are stored as float.\n"
           "//\n";
    h += "// Specialisation: " + std::string(name_of(p_.options.specialize)) + ". ";
    h += runtime() ? "The scene's values and the parameters are read at run time\n"
                     "// (" +
                         std::string(d_.declares_core_records ? "uniform block IsoData"
                                                              : "__constant__ memory") +
                         "): changing them recompiles nothing.\n"
                   : "Every value of the scene is a literal below, so the compiler\n"
                     "// folds it; any change recompiles.\n";
    h += "//\n// Compiled in:\n";
    for (const auto& [key, value] : p_.compiled_in)
      h += "//   " + key + " = " + one_line(value) + "\n";
    if (!p_.at_run_time.empty()) {
      // Names only: their values are this frame's, and the text must not change with them.
      h += "// Read at run time:";
      size_t column = 19;
      for (size_t i = 0; i < p_.at_run_time.size(); ++i) {
        const std::string item =
            " " + p_.at_run_time[i].first + (i + 1 < p_.at_run_time.size() ? "," : "");
        if (column + item.size() > 96) {
          h += "\n//  ";
          column = 4;
        }
        h += item;
        column += item.size();
      }
      h += "\n";
    }
    h += "// Generated for this plan: derivative along the ray ";
    h += p_.core.df_dt ? (p_.core.samples_df_dt ? "yes" : "yes (for the refiner)")
                       : "no (neither the interval test nor the refiner reads it)";
    h += "; shadow rays ";
    h += p_.core.shadows ? "yes\n" : "no\n";
    if (p_.core.extra_rays)
      h += "// Generated for this plan: samples and secondary rays, the bounce stack " +
           std::to_string(p_.core.bounce_depth) + " deep\n";
    out_.append(h, "header");
  }

  std::string core_preamble() const {
    std::string s = d_.core_preamble;
    s = substitute(s, "split_depth", std::to_string(p_.core.split_depth));
    s = substitute(s, "shadow_rays", p_.core.shadows ? "1" : "0");
    s = substitute(s, "test", std::string(name_of(p_.core.test)));
    s = substitute(s, "refine", std::string(name_of(p_.core.refine)));
    return s;
  }

  // --- Data: the types (GLSL), the core's constants (GLSL), the globals (both).

  DataTypeRef scene_type() const {
    // A run-time block has the core's fixed layout (the host packs it so); compiled-in values
    // need room for the plan's own surfaces and lights only. CUDA always has the core's type.
    const Precision precision = p_.options.precision;
    if (runtime() || !d_.declares_core_records) return scene_data_type_of_core(precision);
    return scene_data_type(std::max(p_.scene.surface_count, 1), std::max(p_.scene.light_count, 1),
                           precision);
  }

  DataTypeRef extra_rays_type() const {
    const Precision precision = p_.options.precision;
    if (runtime() || !d_.declares_core_records) return extra_rays_data_type_of_core(precision);
    return extra_rays_data_type(std::max(p_.scene.surface_count, 1), precision);
  }

  std::string type_name(const DataType& t) const { return type_name_in(d_, t); }

  void declare_records(const DataType& t, std::set<std::string>& done, std::string& out) const {
    declare_records_in(d_, t, done, out);
  }

  std::string literal(const DataType& t, const DataValue* v, const std::string& indent) const {
    switch (t.kind) {
      case DataType::Kind::f32:
      case DataType::Kind::f64:
        return format_literal(v ? v->number : 0.0, d_);
      case DataType::Kind::i32:
        return std::to_string(v ? static_cast<long long>(v->number) : 0);
      case DataType::Kind::vec3:
      case DataType::Kind::dvec3: {
        std::string s = d_.vec3_literal;
        for (int c = 0; c < 3; ++c)
          s = substitute(s, std::to_string(c), format_literal(v ? v->vec[c] : 0.0, d_));
        return s;
      }
      case DataType::Kind::record:
      case DataType::Kind::array:
        return aggregate_literal(t, v, indent);
    }
    return "?";
  }

  std::string aggregate_literal(const DataType& t, const DataValue* v,
                                const std::string& indent) const {
    const bool record = t.kind == DataType::Kind::record;
    std::vector<std::string> parts, notes;
    const std::string inner = indent + "    ";
    if (record) {
      for (size_t i = 0; i < t.fields.size(); ++i) {
        parts.push_back(literal(*t.fields[i].type, v ? &v->parts[i] : nullptr, inner));
        notes.push_back(t.fields[i].name);
      }
    } else {
      const size_t given = v ? v->parts.size() : 0;
      // GLSL's array constructor lists every element; C++ aggregates zero what they omit.
      const size_t n = d_.declares_core_records ? size_t(t.count) : given;
      for (size_t i = 0; i < n; ++i) {
        parts.push_back(literal(*t.element, i < given ? &v->parts[i] : nullptr, inner));
        // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "lit" + std::string chains.
        notes.push_back(std::string("[").append(std::to_string(i)).append("]"));
      }
    }
    std::string pattern = record ? d_.record_literal : d_.array_literal;
    pattern = substitute(pattern, "type", type_name(t));
    pattern = substitute(pattern, "count", std::to_string(t.count));
    const size_t at = pattern.find("{parts}");
    const std::string open = pattern.substr(0, at), close = pattern.substr(at + 7);

    std::string flat;
    for (size_t i = 0; i < parts.size(); ++i) flat += (i ? ", " : "") + parts[i];
    if (flat.find('\n') == std::string::npos && open.size() + flat.size() + close.size() <= 72)
      return open + flat + close;
    // Too long for a line: one part a line, each named by its field in a comment.
    std::string s = open + "\n";
    for (size_t i = 0; i < parts.size(); ++i)
      s += inner + parts[i] + (i + 1 < parts.size() ? "," : "") + "  // " + notes[i] + "\n";
    return s + indent + close;
  }

  void data() {
    std::string s = "\n// ---- Data (common/codegen/program_data.h): the scene as core::SceneData";
    s += p_.params_type ? " and the parameters,\n" : ",\n";
    s += runtime() ? "// read at run time.\n" : "// compiled in.\n";
    if (!d_.int_constant.empty()) {
      std::vector<std::pair<std::string, int>> constants = core_int_constants();
      constants.emplace_back("kSplitStackDepth", p_.core.split_depth);
      if (p_.core.extra_rays) {
        constants.emplace_back("kBounceStackDepth", p_.core.bounce_depth);
        constants.emplace_back("kMaxSamplesPerSide", core::kMaxSamplesPerSide);
      }
      for (const auto& [name, value] : constants)
        s += substitute(substitute(d_.int_constant, "name", name), "value", std::to_string(value)) +
             "\n";
      s += shape_text();
    }
    const DataTypeRef scene = scene_type();
    std::set<std::string> declared;
    declare_records(*scene, declared, s);
    if (p_.params_type) declare_records(*p_.params_type, declared, s);
    const DataTypeRef rays = p_.core.extra_rays ? extra_rays_type() : nullptr;
    if (rays) declare_records(*rays, declared, s);
    if (!d_.declares_core_records) {
      // The host copies its own bytes into these; a layout the two compilers disagree on would
      // scramble the scene silently, so it is a compile error instead (size from the host).
      s += "static_assert(sizeof(" + type_name(*scene) +
           ") == " + std::to_string(size_of(*scene, LayoutRule::c)) +
           ",\n              \"host and device disagree on SceneData's layout\");\n";
      if (rays)
        s += "static_assert(sizeof(" + type_name(*rays) +
             ") == " + std::to_string(size_of(*rays, LayoutRule::c)) +
             ",\n              \"host and device disagree on ExtraRaysData's layout\");\n";
    }

    struct Global {
      const char* name;
      DataTypeRef type;
      const DataValue* value;
    };
    // The scene last, as glsl_uniform_block_type lays the block out (scene_data.h says why).
    std::vector<Global> globals;
    if (p_.params_type) globals.push_back({kParamsSymbol, p_.params_type, &p_.params_value});
    if (rays) globals.push_back({kExtraRaysSymbol, rays, &p_.extra_rays_value});
    globals.push_back({kSceneSymbol, scene, &p_.scene_value});
    if (runtime()) {
      if (!d_.runtime_block_begin.empty()) s += d_.runtime_block_begin + "\n";
      for (const Global& g : globals)
        s += substitute(substitute(d_.runtime_member, "type", type_name(*g.type)), "name", g.name) +
             "\n";
      if (!d_.runtime_block_end.empty()) s += d_.runtime_block_end + "\n";
    } else {
      for (const Global& g : globals) {
        std::string line = substitute(d_.constant_global, "type", type_name(*g.type));
        line = substitute(line, "name", g.name);
        s += substitute(line, "value", literal(*g.type, g.value, "")) + "\n";
      }
    }
    out_.append(s, "data");
  }

  // The scene's structure as compile-time facts, in either policy: the plan compiles its
  // surfaces in, so their number and kinds (and the number of lights) decide the code as the
  // expressions do. The kind is one literal where every surface has the same kind, else a
  // choice on k that folds wherever k is a constant (the unrolled loop over surfaces).
  std::string shape_text() const {
    const int n = p_.scene.surface_count;
    std::string kind = std::to_string(n > 0 ? p_.scene.surfaces[n - 1].kind : 0);
    for (int k = n - 2; k >= 0; --k)
      if (p_.scene.surfaces[k].kind != p_.scene.surfaces[k + 1].kind || kind.find('?') != kind.npos)
        kind = "k == " + std::to_string(k) + " ? " + std::to_string(p_.scene.surfaces[k].kind) +
               " : " + kind;
    const auto count = [this](const char* name, int value) {
      return substitute(substitute(d_.shape_count, "name", name), "value", std::to_string(value)) +
             "\n";
    };
    return "// The scene's structure, compiled in (march_core.h, SceneShape): the loops over\n"
           "// surfaces and lights run to these bounds, and each surface's kind is a constant.\n" +
           count("kSurfaceCount", n) + count("kLightCount", p_.scene.light_count) +
           substitute(d_.shape_kind, "body", kind) + "\n";
  }

  // --- The implicit surfaces' generated functions, and the dispatch over them.

  void surfaces() {
    for (const SurfaceFunctions& sf : p_.surfaces) {
      const Surface& s = sf.surface->surface;
      std::string code;
      try {
        code =
            emit_surface_functions(sf.surface->code, sf.index, d_, p_.param_names, p_.core.df_dt);
      } catch (const Error& e) {
        throw Error("surface '" + s.name + "' (f = \"" + one_line(s.f) + "\"): no " + d_.language +
                        " can be generated: " + e.message(),
                    s.f_where, s.name + ".f");
      }
      const std::string n = std::to_string(sf.index);
      if (p_.core.range)
        code += "\n// Surface " + n +
                ": f over the ray segment o + [t0, t1] d, in interval "
                "arithmetic.\n" +
                emit_extension_function(sf.surface->code.f, d_, "f_range_" + n, p_.param_names,
                                        Extension::range);
      if (p_.core.affine)
        code += "\n// Surface " + n +
                ": f over the ray segment o + [t0, t1] d, in reduced "
                "affine arithmetic.\n" +
                emit_extension_function(sf.surface->code.f, d_, "f_affine_" + n, p_.param_names,
                                        Extension::affine);
      if (p_.core.slope_range)
        code += "\n// Surface " + n +
                ": df/dt over the ray segment o + [t0, t1] d, in interval "
                "arithmetic.\n" +
                emit_extension_function(expr::slope_program(sf.surface->code), d_,
                                        "f_slope_range_" + n, p_.param_names, Extension::range);
      if (p_.core.ray_poly)
        code.append("\n").append(
            emit_ray_poly_function(sf.surface->code, sf.index, d_, p_.param_names));
      out_.append("\n" + code, "surface " + s.name, sf.index);
    }
  }

  void dispatch() {
    const std::string q = d_.function_qualifier.empty() ? "" : d_.function_qualifier + " ";
    std::string f = q + d_.scalar + " surface_f(int k, " + d_.vec3 + " p) {\n";
    std::string fd = q + d_.scalar + " surface_f_dfdt(int k, " + d_.vec3 + " p, " + d_.vec3 +
                     " d, " + substitute(d_.out_param, "name", "df_dt") +
                     ") {\n  df_dt = " + format_literal(0.0, d_) + ";\n";
    std::string g = q + d_.vec3 + " surface_grad(int k, " + d_.vec3 + " p) {\n";
    std::string r = q + d_.range_type + " surface_f_range(int k, " + d_.vec3 + " o, " + d_.vec3 +
                    " d, " + d_.scalar + " t0, " + d_.scalar + " t1) {\n";
    std::string a = q + d_.affine_type + " surface_f_affine(int k, " + d_.vec3 + " o, " + d_.vec3 +
                    " d, " + d_.scalar + " t0, " + d_.scalar + " t1) {\n";
    std::string sr = q + d_.range_type + " surface_f_slope_range(int k, " + d_.vec3 + " o, " +
                     d_.vec3 + " d, " + d_.scalar + " t0, " + d_.scalar + " t1) {\n";
    // The polynomial's coefficients go into the record the core keeps per ray (its
    // TestState); an index without a polynomial gets degree 0 and a NaN coefficient.
    std::string rp =
        q + "void surface_ray_poly(int k, " + d_.vec3 + " o, " + d_.vec3 + " d, " +
        substitute(substitute(d_.inout_param, "type", d_.ray_poly_type), "name", "poly") + ") {\n";
    std::string cases_f, cases_fd, cases_g, cases_r, cases_a, cases_sr, cases_rp;
    for (const SurfaceFunctions& sf : p_.surfaces) {
      const std::string n = std::to_string(sf.index);
      cases_f += "    case " + n + ": return f_" + n + "(p);\n";
      cases_fd += "    case " + n + ": return f_dfdt_" + n + "(p, d, df_dt);\n";
      cases_g += "    case " + n + ": return grad_f_" + n + "(p);\n";
      cases_r += "    case " + n + ": return f_range_" + n + "(o, d, t0, t1);\n";
      cases_a += "    case " + n + ": return f_affine_" + n + "(o, d, t0, t1);\n";
      cases_sr += "    case " + n + ": return f_slope_range_" + n + "(o, d, t0, t1);\n";
      const int degree = sf.surface->code.ray_degree;
      if (degree >= 0) {
        std::string call = "poly.c[0] = ray_poly_" + n + "(o, d";
        for (int i = 1; i <= degree; ++i) call += ", poly.c[" + std::to_string(i) + "]";
        cases_rp += "    case " + n + ":\n      poly.n = " + std::to_string(degree) + ";\n      " +
                    call + ");\n      return;\n";
      }
    }
    if (!p_.surfaces.empty()) {
      f += "  switch (k) {\n" + cases_f + "  }\n";
      fd += "  switch (k) {\n" + cases_fd + "  }\n";
      g += "  switch (k) {\n" + cases_g + "  }\n";
      r += "  switch (k) {\n" + cases_r + "  }\n";
      a += "  switch (k) {\n" + cases_a + "  }\n";
      sr += "  switch (k) {\n" + cases_sr + "  }\n";
      if (!cases_rp.empty()) rp += "  switch (k) {\n" + cases_rp + "  }\n";
    }
    const std::string zero = format_literal(0.0, d_);
    f += "  return " + d_.nan + ";\n}\n";
    fd += "  return " + d_.nan + ";\n}\n";
    std::string zero_vec = d_.vec3_ctor;
    for (int c = 0; c < 3; ++c) zero_vec = substitute(zero_vec, std::to_string(c), zero);
    g += "  return " + zero_vec + ";\n}\n";
    r += "  return " + substitute(substitute(d_.range_ctor, "0", d_.nan), "1", d_.nan) + ";\n}\n";
    a += "  return a_point(" + d_.nan + ");\n}\n";
    sr += "  return " + substitute(substitute(d_.range_ctor, "0", d_.nan), "1", d_.nan) + ";\n}\n";
    rp += "  poly.n = 0;\n  poly.c[0] = " + d_.nan + ";\n}\n";
    std::string out =
        "\n// ---- The surfaces by index, as the marching core asks for them. Closed-form "
        "surfaces\n"
        "// never reach these; an index without an implicit surface gets f = NaN (an invalid\n"
        "// root, were one ever asked for), a zero gradient and a NaN range, the same in every\n"
        "// dialect.\n";
    out_.append(out + f + (p_.core.df_dt ? fd : "") + g + (p_.core.range ? r : "") +
                    (p_.core.affine ? a : "") + (p_.core.slope_range ? sr : "") +
                    (p_.core.ray_poly ? rp : ""),
                "dispatch");
  }

  // --- The marching core: in GLSL its twin's templates, around the surfaces' code; in CUDA
  // the adaptor to its interface (the core itself came with the preamble).

  void append_templates(const std::vector<std::string>& names) {
    std::vector<Splice> splices = extra_rays_splices();
    if (d_.int_constant.empty()) {
      std::string shape = shape_text();
      for (size_t at = shape.find("\n//"); at != shape.npos; at = shape.find("\n//", at + 3))
        shape.insert(at + 1, "  ");  // the comment indented as the members under it
      shape.pop_back();
      splices.push_back({"shape", "  " + shape, "scene shape"});
    }
    if (p_.core.shadows)
      splices.push_back({"shadow_test", std::string(template_text("glsl/shadow_test.glsl")),
                         "glsl/shadow_test.glsl"});
    // The CUDA adaptor's member functions, in the program's scalar and its aliases.
    const auto adaptor = [this](std::string text) {
      text = substitute(text, "R", d_.scalar);
      text = substitute(text, "V", d_.vec3);
      text = substitute(text, "G", d_.range_type);
      text = substitute(text, "A", d_.affine_type);
      return substitute(text, "P", d_.ray_poly_type);
    };
    if (p_.core.df_dt)
      splices.push_back(
          {"f_dfdt",
           adaptor("  __device__ {R} f_dfdt(int k, {V} p, {V} d, {R}& df_dt) const {\n"
                   "    return surface_f_dfdt(k, p, d, df_dt);\n  }"),
           "cuda/surfaces.cu"});
    if (p_.core.affine)
      splices.push_back({"f_affine",
                         adaptor("  __device__ {A} f_affine(int k, {V} o, {V} d, {R} t0, {R} t1) "
                                 "const {\n    return surface_f_affine(k, o, d, t0, t1);\n  }"),
                         "cuda/surfaces.cu"});
    if (p_.core.slope_range)
      splices.push_back(
          {"f_slope_range",
           adaptor("  __device__ {G} f_slope_range(int k, {V} o, {V} d, {R} t0, "
                   "{R} t1) const {\n    return surface_f_slope_range(k, o, d, t0, t1);\n  }"),
           "cuda/surfaces.cu"});
    if (p_.core.ray_poly)
      splices.push_back({"ray_poly",
                         adaptor("  __device__ void ray_poly(int k, {V} o, {V} d, {P}& poly) const "
                                 "{\n    surface_ray_poly(k, o, d, poly);\n  }"),
                         "cuda/surfaces.cu"});
    if (p_.core.range)
      splices.push_back({"f_range",
                         adaptor("  __device__ {G} f_range(int k, {V} o, {V} d, {R} t0, {R} t1) "
                                 "const {\n    return surface_f_range(k, o, d, t0, t1);\n  }"),
                         "cuda/surfaces.cu"});
    for (std::string name : names) {
      name = substitute(name, "test", std::string(isotrace::name_of(p_.core.test)));
      name = substitute(name, "refine", std::string(isotrace::name_of(p_.core.refine)));
      name = substitute(name, "sample", p_.core.samples_df_dt ? "f_dfdt" : "f");
      out_.append("\n", name);
      append_template(out_, name, splices);
    }
  }

  // The extra rays' twins before render_pixel, and their entry point in its place (GLSL's
  // shade.glsl, CUDA's main_kernel.cu); nothing for a plan without them.
  std::vector<Splice> extra_rays_splices() const {
    std::vector<Splice> splices;
    if (!p_.core.extra_rays) return splices;
    for (const std::string& name : d_.extra_rays_templates)
      splices.push_back({"extra_rays", expr::cat({"\n", template_text(name)}), name});
    splices.push_back({"pixel_rays", d_.pixel_rays_call, "extra rays"});
    return splices;
  }

  void core_before_surfaces() {
    std::vector<std::string> names = d_.core_before_surfaces;
    // Affine arithmetic falls back on intervals for what it does not keep linear.
    if ((p_.core.range || p_.core.affine || p_.core.slope_range) && !d_.range_template.empty())
      names.push_back(d_.range_template);
    if (p_.core.affine && !d_.affine_template.empty()) names.push_back(d_.affine_template);
    if (p_.core.ray_poly && !d_.ray_poly_template.empty()) names.push_back(d_.ray_poly_template);
    append_templates(names);
  }

  void core_after_dispatch() {
    std::vector<std::string> names;
    for (const std::string& name : d_.core_after_dispatch) {
      if (p_.core.fixed_step && !d_.fixed_step_template.empty() &&
          name.find("{test}") != std::string::npos)
        names.push_back(d_.fixed_step_template);
      names.push_back(name);
    }
    append_templates(names);
  }

  void entry() {
    const ProgramOptions& o = p_.options;
    std::string name;
    switch (o.target) {
      case Target::glsl_fragment:
        name = d_.fragment_entry;
        break;
      case Target::glsl_compute:
        name = d_.compute_entry;
        break;
      case Target::cuda_kernel:
        name = d_.kernel_entry;
        break;
    }
    std::string group = substitute(d_.work_group, "x", std::to_string(o.group_x));
    group = substitute(group, "y", std::to_string(o.group_y));
    group = substitute(group, "threads", std::to_string(o.group_x * o.group_y));
    std::vector<Splice> splices = extra_rays_splices();
    splices.push_back({"work_group", group, "work group"});
    for (ChannelOutputText& c : channel_output_texts(o.channels, o.target))
      splices.push_back({c.splice, std::move(c.text),
                         "--channels " + std::string(isotrace::name_of(o.channels))});
    out_.append("\n", name);
    append_template(out_, name, splices);
  }

  const GpuProgram& p_;
  const Dialect& d_;
  ProgramText out_;
};

}  // namespace

std::string glsl_type_name(const DataType& t, Precision precision) {
  return type_name_in(glsl_dialect(precision), t);
}

std::string glsl_member(const DataField& f, Precision precision) {
  return member_in(glsl_dialect(precision), f);
}

void glsl_declare_records(const DataType& t, Precision precision, std::set<std::string>& done,
                          std::string& out) {
  declare_records_in(glsl_dialect(precision), t, done, out);
}

ProgramText print_program(const GpuProgram& program) {
  return Printer(program).print();
}

std::optional<std::string> precision_refusal(const Plan& plan, Target target, Precision precision) {
  if (precision == Precision::f32) return std::nullopt;
  const Dialect& d = dialect_of(target, precision);
  // Only a dialect that lacks something in this precision can refuse for it.
  bool lacks = !d.double_tests.empty();
  for (const std::string& spelling : d.ops)
    lacks |= spelling.empty() && !d.missing_op_reason.empty();
  if (!lacks) return std::nullopt;
  ProgramOptions options;
  options.target = target;
  options.precision = precision;
  try {
    print_program(describe_program(plan, options));
  } catch (const Error& e) {
    return e.message();
  }
  return std::nullopt;
}

}  // namespace isotrace::codegen
