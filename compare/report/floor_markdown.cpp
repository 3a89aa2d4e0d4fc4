#include "compare/report/floor_markdown.h"

#include <cmath>
#include <sstream>

#include "compare/report/bench_output.h"
#include "compare/report/markdown_escape.h"
#include "compare/report/markdown_table.h"
#include "compare/report/number_text.h"

namespace isotrace {

// The texts are escaped (markdown_escape.h): a merged bench reads the card, the rows and the
// kernels' figures from slice files, which can hold anyone's text.
std::string floor_markdown(const BenchResult& result) {
  std::ostringstream md;
  md << "## Floors\n\n";
  if (const auto& p = result.peaks.peaks) {
    md << markdown_text(p->name) << " (CUDA device " << p->ordinal << ", compute capability "
       << p->cc_major << "." << p->cc_minor << "): " << p->sm_count << " SMs at "
       << fixed(p->sm_clock_khz / 1e6, 3) << " GHz, " << p->per_sm.fp32_lanes << " FP32 lanes and "
       << p->per_sm.sfu << " SFU results per SM and clock: " << fixed(p->fp32_ops_per_s() / 1e12, 1)
       << " T FP32 operations/s, " << fixed(p->sfu_ops_per_s() / 1e12, 2)
       << " T SFU results/s; memory " << fixed(2 * p->memory_clock_khz / 1e6, 3) << " GT/s x "
       << p->memory_bus_bits << " bits = " << fixed(p->bytes_per_s() / 1e9, 0) << " GB/s. "
       << kPeaksSource << ". The GL paths on this card are held to the same figures.\n\n";
  } else {
    md << "No card's peaks: " << markdown_text(result.peaks.why_not)
       << ". The floors read n/a.\n\n";
  }
  md << "Work is counted from the generated code's operations times the evaluations each path "
        "reports (Frame steps), shading included: the interval test's samples at the program "
        "they run (f with df/dt for a test that reads the slope; a counting frame of the same "
        "path says how many they were: samples %), every other evaluation at f alone; bytes "
        "are every channel the frame writes. A floor is that work at the card's peak rate; the "
        "largest binds. % of floor = 100 x floor / GPU p50 (100 % runs at the floor). Back to "
        "back: "
        "the frames issued between one pair of events or timestamps, per frame; empty kernel: "
        "an empty kernel (compute shader) over the same grid timed as a frame is, the launch "
        "and event overhead inside every GPU time. Registers and occupancy: ptxas's, for the "
        "cuda kernel's block (--cuda-block, 8 x 8 unless asked). Lanes busy: the counted "
        "evaluations over those the frame's warps issue when each spends what its busiest lane "
        "spends (warps of 8 x 4 pixels for an 8 x 8 block; the block's or work group's rows of "
        "32 threads otherwise; 8 x 4 taken for the fragment shader); lockstep floor: the floor "
        "of the work so issued, which divergence sets and no kernel can beat without "
        "reordering its rays.\n\n";
  MarkdownTable t({"scene",
                   "configuration",
                   "size",
                   "path",
                   "G FP32 ops",
                   "G SFU ops",
                   "samples %",
                   "MB written",
                   "FP32 ms",
                   "SFU ms",
                   "bytes ms",
                   "floor ms",
                   "binds",
                   "GPU p50 ms",
                   "% of floor",
                   "lanes busy %",
                   "lockstep floor ms",
                   "% of lockstep floor",
                   "back to back ms",
                   "empty kernel ms",
                   "registers",
                   "occupancy"},
                  "llllrrrrrrrrlrrrrrrrrl");
  for (const BenchRow& r : result.rows) {
    if (!r.ok() || !r.work) continue;
    const std::string size = r.size_label();
    std::vector<std::string> cells = {
        markdown_text(r.scene),
        markdown_text(r.configuration()),
        size,
        markdown_text(r.path),
        sig_cell(r.work->total.fp32 / 1e9),
        sig_cell(r.work->total.sfu / 1e9),
        std::isfinite(r.work->sample_share()) ? fixed(100 * r.work->sample_share(), 1) : "-",
        sig_cell(r.work->bytes_written / 1e6)};
    if (r.floor) {
      cells.insert(
          cells.end(),
          {sig_cell(r.floor->fp32_ms), sig_cell(r.floor->sfu_ms), sig_cell(r.floor->bytes_ms),
           sig_cell(r.floor->floor_ms), markdown_text(r.floor->binds),
           r.gpu_time_na.empty() ? fixed(r.gpu_ms.p50, 3) : "n/a", fixed(r.percent_of_floor, 1),
           fixed(100 * r.work->lane_efficiency(), 1), sig_cell(r.floor->lockstep_ms),
           fixed(r.percent_of_lockstep_floor, 1)});
    } else {
      cells.insert(cells.end(),
                   {"n/a", "n/a", "n/a", "n/a", "-", "-", "n/a: " + markdown_text(r.floor_na),
                    fixed(100 * r.work->lane_efficiency(), 1), "n/a", "-"});
    }
    auto kernel = [&](const char* key) {
      auto it = r.kernel.find(key);
      return it == r.kernel.end() ? std::string("-") : markdown_text(it->second);
    };
    cells.insert(cells.end(), {fixed(r.back_to_back_ms, 4), fixed(r.empty_kernel_ms, 4),
                               kernel("cuda.registers"), kernel("cuda.occupancy")});
    t.add(cells);
  }
  md << t.str() << "\n";
  return md.str();
}

}  // namespace isotrace
