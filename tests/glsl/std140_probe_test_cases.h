// The std140 probes (std140_probe.h) as tests, for whichever driver the context has: every
// small block, and the torus's own block (the one the GL path uploads) in float and double.
#pragma once

#include <cstdio>

#include "std140_probe.h"
#include "uniform_block_check.h"

namespace isotrace::glsl_test {

inline void expect_every_probe_std140(const std::string& driver) {
  for (const Std140Probe& p : std140_probes()) {
    const ProbeResult r = probe_std140_block(*p.block, p.unread);
    std::printf("  %s, %s: %s", driver.c_str(), p.name.c_str(), probe_report(r).c_str());
    expect_std140(r, driver + ", " + p.name);
  }
  const Plan plan = plan_of("scenes/poster/torus.toml", 64, 36);
  for (codegen::Precision precision : {codegen::Precision::f32, codegen::Precision::f64}) {
    const std::string what = std::string("the torus's block in ") +
                             (precision == codegen::Precision::f64 ? "double" : "float");
    const ProbeResult r = probe_std140_block(*torus_block(plan, precision));
    std::printf("  %s, %s: %s", driver.c_str(), what.c_str(), probe_report(r).c_str());
    expect_std140(r, driver + ", " + what);
  }
}

// The same blocks placed at the driver's reported offsets: every member must be read where
// the driver reports it, which is what the GL path relies on where the reports leave std140.
// Prints, per block, how many members the driver reports off std140.
inline void expect_every_probe_read_where_reported(const std::string& driver) {
  const auto one = [&](const codegen::DataType& block, const std::set<std::string>& unread,
                       const std::string& what) {
    const ProbeResult r = probe_std140_block(block, unread, Placement::reported);
    const size_t off = expect_reads_where_reported(r, driver + ", " + what);
    std::printf("  %s, %s, placed where reported: block %ld bytes (host %zu), %zu of %zu members "
                "reported off std140, every member read where reported: %s\n",
                driver.c_str(), what.c_str(), r.block_size, r.host_size, off, r.leaves.size(),
                ::testing::Test::HasFailure() ? "no" : "yes");
  };
  for (const Std140Probe& p : std140_probes()) one(*p.block, p.unread, p.name);
  const Plan plan = plan_of("scenes/poster/torus.toml", 64, 36);
  for (codegen::Precision precision : {codegen::Precision::f32, codegen::Precision::f64})
    one(*torus_block(plan, precision), {},
        std::string("the torus's block in ") + (precision == codegen::Precision::f64 ? "double" : "float"));
}

}  // namespace isotrace::glsl_test
