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

}  // namespace isotrace::glsl_test
