// The few lines `isotrace compare` prints: enough to read the result without opening the
// report, and the report's name for the rest. A GPU figure whose clock does not bracket the
// work is "n/a" here as in the report (gpu_clock.h), and the wall-time ratio stands beside it.
#include <iomanip>
#include <ostream>

#include "compare/report/compare_report.h"
#include "compare/report/number_text.h"

namespace isotrace {
namespace {

std::string ratio_text(const stats::RatioEstimate& r) {
  return fixed(r.ratio, 3) + " [" + fixed(r.lo, 3) + ", " + fixed(r.hi, 3) + "]";
}

}  // namespace

void print_compare_summary(const Comparison& c, std::ostream& out) {
  const Plan& p = c.plan;
  const auto options = p.options();
  out << p.scene_name << " " << p.image.width << "x" << p.image.height << ", "
      << options.at("march.test") << " + " << options.at("march.refine") << ", step "
      << options.at("march.step") << ": " << c.request.frames << " frames after "
      << c.request.warmup << " warm-up; GPU programs specialised on "
      << codegen::name_of(c.path_options.specialize) << "; every path wrote --channels "
      << name_of(c.path_options.channels) << "\n";
  size_t width = 4;
  for (const PathRun& r : c.runs) width = std::max(width, r.label.size());
  for (const PathRun& r : c.runs) {
    const bool gpu = r.gpu_time_na.empty();
    auto gpu_ms = [&](double v) { return gpu ? fixed(v, 3) + " ms" : std::string("n/a"); };
    out << "  " << std::left << std::setw(int(width)) << r.label << std::right << "  gpu median "
        << std::setw(12) << gpu_ms(r.gpu_ms.p50) << ", std " << std::setw(11)
        << gpu_ms(r.gpu_ms.std) << ", wall median " << std::setw(9) << fixed(r.wall_ms.p50, 3)
        << " ms  (" << r.device << ")\n";
  }
  for (const PathRun& r : c.runs) {
    if (r.accuracy.empty()) continue;
    auto figure = [&](const char* name) {
      auto it = r.accuracy.find(name);
      return it == r.accuracy.end() ? std::string("-") : sig_cell(it->second);
    };
    out << "  " << r.label << " vs reference: " << figure("missed_roots") << " missed, "
        << figure("false_hits") << " false, " << figure("wrong_roots") << " wrong, "
        << figure("early_hits") << " early; |dt| median " << figure("dt.median") << " p99 "
        << figure("dt.p99") << " max " << figure("dt.max") << "; invalid "
        << figure("invalid_flagged") << " flagged, " << figure("invalid_shaded") << " shaded; "
        << figure("uncertain") << " uncertain\n";
  }
  for (const SkippedPath& s : c.skipped) out << "  " << skipped_line(s) << "\n";
  for (const PairComparison& pair : c.pairs) {
    const FrameDiff& d = pair.diff;
    out << "  " << c.runs[pair.a].label << " vs " << c.runs[pair.b].label << ": ";
    if (d.has_depth())
      out << d.hit_mismatches << " hit mismatches, median |dZ| " << sig_cell(d.abs_dz.p50);
    else
      out << "no depth in the display set";
    if (d.has_colour())
      out << ", PSNR " << psnr_text(d.psnr_db, d.colour_identical()) << " dB";
    else
      out << ", no colour in the depth set";
    if (pair.gpu_ratio) out << ", gpu time ratio " << ratio_text(*pair.gpu_ratio);
    if (!pair.gpu_ratio_na.empty()) {
      // The reason in full is the note below; here, whose clock it is.
      const PathRun& na = c.runs[c.runs[pair.a].gpu_time_na.empty() ? pair.b : pair.a];
      out << ", gpu time ratio n/a (" << na.label << "'s GPU clock does not bracket its work)";
    }
    if (pair.wall_ratio) out << ", wall time ratio " << ratio_text(*pair.wall_ratio);
    if (const std::string math = pair_math_mode(c, pair); !math.empty()) out << " (" << math << ")";
    out << "\n";
  }
  for (const std::string& note : comparison_notes(c)) out << "note: " << note << "\n";
}

}  // namespace isotrace
