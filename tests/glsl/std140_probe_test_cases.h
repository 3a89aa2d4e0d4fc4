// The std140 probes (std140_probe.h) as tests, for whichever driver the context has: every
// small block, and the torus's own block (the one the GL path uploads) in float and double.
#pragma once

#include <cstdio>
#include <set>
#include <string>

#include "std140_probe.h"
#include "uniform_block_check.h"

namespace isotrace::glsl_test {

// Calls `probe(block, unread, name)` for every small probe block, then for the torus's block
// in float and in double.
template <class Probe>
void for_every_probe_block(Probe&& probe) {
  for (const Std140Probe& p : std140_probes()) probe(*p.block, p.unread, p.name);
  const Plan plan = plan_of("scenes/poster/torus.toml", 64, 36);
  for (codegen::Precision precision : {codegen::Precision::f32, codegen::Precision::f64})
    probe(*torus_block(plan, precision), std::set<std::string>{},
          std::string("the torus's block in ") +
              (precision == codegen::Precision::f64 ? "double" : "float"));
}

inline void expect_every_probe_std140(const std::string& driver) {
  for_every_probe_block([&](const codegen::DataType& block, const std::set<std::string>& unread,
                            const std::string& what) {
    const ProbeResult r = probe_std140_block(block, unread);
    std::printf("  %s, %s: %s", driver.c_str(), what.c_str(), probe_report(r).c_str());
    expect_std140(r, driver + ", " + what);
  });
}

// The same blocks placed at the driver's reported offsets: every member must be read where
// the driver reports it, which is what the GL path relies on where the reports leave std140.
// Prints, per block, how many members the driver reports off std140.
inline void expect_every_probe_read_where_reported(const std::string& driver) {
  for_every_probe_block([&](const codegen::DataType& block, const std::set<std::string>& unread,
                            const std::string& what) {
    const ProbeResult r = probe_std140_block(block, unread, Placement::reported);
    const ProbeTally t = expect_reads_where_reported(r, driver + ", " + what);
    std::printf(
        "  %s, %s, placed where reported: block %ld bytes (host %zu), %zu of %zu members "
        "reported off std140, %zu read elsewhere than reported\n",
        driver.c_str(), what.c_str(), r.block_size, r.host_size, t.reports, r.leaves.size(),
        t.reads);
  });
}

}  // namespace isotrace::glsl_test
