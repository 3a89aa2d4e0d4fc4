// The floor of a bench row (compare/harness/counted_work.h): the op counts of the generated
// code times the evaluations spent, against counts made by hand for two scenes; the floors a
// card's peaks imply and the one that binds; and the columns every bench file carries, with
// figures where the row ran on the card and "n/a" with the reason where it did not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/scene/scene_loader.h"
#include "compare/harness/bench_matrix.h"
#include "compare/harness/counted_work.h"
#include "compare/report/bench_output.h"
#include "compare/report/floor_markdown.h"
#include "fake_paths.h"

namespace isotrace {
namespace {

constexpr float kMiss = std::numeric_limits<float>::infinity();

// A frame of four pixels whose evaluation counts and hits the test chooses.
Frame frame_of(std::vector<std::uint32_t> steps, std::vector<float> z) {
  Frame f(4, 1);
  f.steps = std::move(steps);
  f.z = std::move(z);
  return f;
}

// An H100 SXM as its driver reports it (the figures the fake driver gives, too).
DevicePeaks h100() {
  DevicePeaks p;
  p.name = "NVIDIA H100 80GB HBM3";
  p.cc_major = 9;
  p.sm_count = 132;
  p.sm_clock_khz = 1980000;
  p.memory_clock_khz = 2619000;
  p.memory_bus_bits = 5120;
  p.per_sm = *fp32_and_sfu_per_sm(9, 0);
  return p;
}

TEST(CountedWork, BlobbyMatchesTheHandCount) {
  const Plan plan = make_plan(load_scene("scenes/poster/blobby.toml"));
  // By hand, from the generated code (isotrace check scenes/poster/blobby.toml --emit cuda)
  // and the counting rules of counted_work.cpp:
  //  - f = x^2 + y^2 + z^2 + sin(4x) - cos(4y) + sin(4z) - 1: 3 squares, 3 scalings by 4 and 6
  //    adds or subtracts (12 FP32) and 3 transcendentals (1 SFU + 1 FP32 each): 15 FP32, 3 SFU;
  //    with the point on the ray (o + t d: 6) an evaluation is 21 FP32, 3 SFU.
  //  - a pixel: the primary ray (33 FP32, 5 SFU) and the bounding sphere's test (21): 54, 5.
  //  - a hit: the point (6), the gradient (2x + 4 cos 4x, 4 sin 4y + 2y, 2z + 4 cos 4z: 12 FP32
  //    and 3 transcendentals, so 15 and 3), normalize (9, 2), face_forward, ambient and -dir
  //    (11), and the one light lit (55, 5): 96 FP32, 10 SFU.
  // Four pixels, 10 + 20 + 0 + 30 = 60 evaluations, two hits:
  //   FP32 4 x 54 + 60 x 21 + 2 x 96 = 1668, SFU 4 x 5 + 60 x 3 + 2 x 10 = 220.
  const FrameWork w = count_frame_work(plan, frame_of({10, 20, 0, 30}, {1.f, 2.f, kMiss, kMiss}));
  EXPECT_EQ(w.evaluations, 60);
  EXPECT_EQ(w.hits, 2);
  EXPECT_EQ(w.per_evaluation.fp32, 21);
  EXPECT_EQ(w.per_evaluation.sfu, 3);
  EXPECT_EQ(w.per_pixel.fp32, 54);
  EXPECT_EQ(w.per_hit.fp32, 96);
  EXPECT_EQ(w.per_hit.sfu, 10);
  EXPECT_EQ(w.total.fp32, 1668);
  EXPECT_EQ(w.total.sfu, 220);
  // rgba, Z, the normal (8 floats) and four 32-bit counters: 48 bytes a pixel.
  EXPECT_EQ(w.bytes_written, 4 * 48);
}

// With a counting frame (Frame's kStepsOfSamples), blobby's taylor samples are priced at f with
// df/dt. By hand (isotrace check scenes/poster/blobby.toml prints "ops f+df/dt: 32 (add/mul 26,
// transcendental 6)"): df/dt = (2x + 4 cos 4x) dx + (2y + 4 sin 4y) dy + (2z + 4 cos 4z) dz adds
// to f's 12 add/mul 2x, 2y, 2z, the three scalings by 4, three sums, three products with d and
// two adds (14: 26 in all), and cos 4x, sin 4y, cos 4z, each the partner of f's sin 4x, cos 4y,
// sin 4z (three sincos pairs sharing their scale): FP32 26 + 6 - 3 = 29, SFU 6; with the point
// on the ray 35 FP32, 6 SFU a sample. Of the 60 evaluations 41 are samples:
//   FP32 4 x 54 + 41 x 35 + 19 x 21 + 2 x 96 = 2242, SFU 4 x 5 + 41 x 6 + 19 x 3 + 2 x 10 = 343.
// One 8 x 4 warp holds the four pixels: its busiest lane takes 20 samples and 10 other
// evaluations, each lane of the 32 priced so: 32 x (54 + 20 x 35 + 10 x 21 + 96) = 33920 FP32.
TEST(CountedWork, ACountingFramePricesBlobbysSamplesAtFWithDfDt) {
  const Plan plan = make_plan(load_scene("scenes/poster/blobby.toml"));
  const Frame counted = frame_of({10, 20, 0, 30}, {1.f, 2.f, kMiss, kMiss});
  Frame samples = frame_of({6, 15, 0, 20}, {1.f, 2.f, kMiss, kMiss});
  samples.metadata[kStepsKey] = kStepsOfSamples;
  const FrameWork w = count_frame_work(plan, counted, ChannelSet::full, {}, &samples);
  EXPECT_TRUE(w.samples_counted());
  EXPECT_EQ(w.samples, 41);
  EXPECT_EQ(w.per_sample.fp32, 35);
  EXPECT_EQ(w.per_sample.sfu, 6);
  EXPECT_EQ(w.per_evaluation.fp32, 21);
  EXPECT_EQ(w.total.fp32, 2242);
  EXPECT_EQ(w.total.sfu, 343);
  EXPECT_EQ(w.lockstep_samples, 32 * 20);
  EXPECT_EQ(w.lockstep_others, 32 * 10);
  EXPECT_EQ(w.lockstep_total.fp32, 33920);
  // Without it every evaluation is f's, as before (BlobbyMatchesTheHandCount).
  const FrameWork plain = count_frame_work(plan, counted);
  EXPECT_FALSE(plain.samples_counted());
  EXPECT_EQ(plain.total.fp32, 1668);
  EXPECT_EQ(plain.per_sample.fp32, plain.per_evaluation.fp32);
}

// A frame that is not the counting frame of the counted one is refused, saying why.
TEST(CountedWork, ACountingFrameThatDoesNotMatchIsRefused) {
  const Plan plan = make_plan(load_scene("scenes/poster/blobby.toml"));
  const Frame counted = frame_of({10, 20, 0, 30}, {1.f, 2.f, kMiss, kMiss});
  auto refusal = [&](const Frame& samples) {
    try {
      count_frame_work(plan, counted, ChannelSet::full, {}, &samples);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Frame unmarked = frame_of({6, 15, 0, 20}, {1.f, 2.f, kMiss, kMiss});
  EXPECT_NE(refusal(unmarked).find("not its samples"), std::string::npos) << refusal(unmarked);
  Frame more = unmarked;
  more.metadata[kStepsKey] = kStepsOfSamples;
  more.steps[3] = 31;
  EXPECT_NE(refusal(more).find("31 samples at pixel (3, 0)"), std::string::npos) << refusal(more);
  Frame smaller(2, 1);
  smaller.metadata[kStepsKey] = kStepsOfSamples;
  EXPECT_NE(refusal(smaller).find("is 2x1"), std::string::npos) << refusal(smaller);
}

// The bytes follow the run's channel set (common/image/channel_set.h); the op counts do not,
// since every set marches and shades the same rays: display is one RGBA8 word a pixel, depth
// one float (Z, +inf for a miss, so the hit mask costs nothing more).
TEST(CountedWork, BytesFollowTheChannelSet) {
  const Plan plan = make_plan(load_scene("scenes/poster/blobby.toml"));
  const Frame counted = frame_of({10, 20, 0, 30}, {1.f, 2.f, kMiss, kMiss});
  const FrameWork full = count_frame_work(plan, counted, ChannelSet::full);
  const FrameWork display = count_frame_work(plan, counted, ChannelSet::display);
  const FrameWork depth = count_frame_work(plan, counted, ChannelSet::depth);
  EXPECT_EQ(full.bytes_written, 4 * 48);
  EXPECT_EQ(display.bytes_written, 4 * 4);
  EXPECT_EQ(depth.bytes_written, 4 * 4);
  EXPECT_EQ(display.channels, ChannelSet::display);
  for (const FrameWork* w : {&display, &depth}) {
    EXPECT_EQ(w->total.fp32, 1668);
    EXPECT_EQ(w->total.sfu, 220);
  }
  EXPECT_EQ(frame_bytes_written(Frame(1920, 1080), ChannelSet::display), 4.0 * 1920 * 1080);
  EXPECT_EQ(bytes_per_pixel(ChannelSet::full), 48);
  EXPECT_EQ(bytes_per_pixel(ChannelSet::display), 4);
  EXPECT_EQ(bytes_per_pixel(ChannelSet::depth), 4);
  // A display or depth frame carries no counters: its work is counted from a full frame.
  try {
    count_frame_work(plan, Frame(4, 1, ChannelSet::display), ChannelSet::display);
    FAIL() << "counted a frame without steps";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("--channels display"), std::string::npos) << e.message();
  }
  EXPECT_THROW(count_frame_work(plan, Frame(4, 1, ChannelSet::depth), ChannelSet::depth), Error);
}

TEST(CountedWork, ASmallerSetLowersTheBytesFloor) {
  // 1920x1080 in RGBA8 is 8.29 MB: 2.47 us at 3.35 TB/s, a twelfth of the full set's 29.7 us.
  FrameWork w;
  w.total = {64.0 * 1920 * 1080, 0};
  w.bytes_written =
      frame_bytes_written(Frame(1920, 1080, ChannelSet::display), ChannelSet::display);
  const WorkFloor f = floor_of(w, h100());
  EXPECT_NEAR(f.bytes_ms, 0.02969 / 12, 0.00001);
  EXPECT_EQ(f.binds, "bytes");
}

TEST(CountedWork, ThreeSpheresMatchesTheHandCount) {
  const Plan plan = make_plan(load_scene("scenes/poster/three-spheres.toml"));
  // By hand: no implicit surface, so no evaluation. A pixel: the primary ray (33, 5) and each
  // of the three spheres' tests to the discriminant (21 each): 96 FP32, 5 SFU. A hit: the
  // point (6), the sphere's normal (p - c and normalize: 12, 2), 11 for facing and ambient,
  // and two lights lit (2 x (55, 5)): 139 FP32, 12 SFU. Four pixels, three hits:
  //   FP32 4 x 96 + 3 x 139 = 801, SFU 4 x 5 + 3 x 12 = 56.
  const FrameWork w = count_frame_work(plan, frame_of({0, 0, 0, 0}, {1.f, 2.f, 3.f, kMiss}));
  EXPECT_EQ(w.per_pixel.fp32, 96);
  EXPECT_EQ(w.per_hit.fp32, 139);
  EXPECT_EQ(w.per_hit.sfu, 12);
  EXPECT_EQ(w.total.fp32, 801);
  EXPECT_EQ(w.total.sfu, 56);
}

TEST(CountedWork, ABigFrameOfLittleArithmeticIsBoundByItsBytes) {
  // 1920x1080 at 48 bytes a pixel is 99.5 MB: 29.7 us at 3.35 TB/s, against 2 us of FP32 for
  // 64 operations a pixel at 66.9 T/s.
  FrameWork w;
  w.total = {64.0 * 1920 * 1080, 0};
  w.bytes_written = 48.0 * 1920 * 1080;
  const WorkFloor f = floor_of(w, h100());
  EXPECT_EQ(f.binds, "bytes");
  EXPECT_NEAR(f.bytes_ms, 0.02969, 0.00001);
  EXPECT_NEAR(f.fp32_ms, 0.00198, 0.00001);
  EXPECT_EQ(f.floor_ms, f.bytes_ms);
  EXPECT_NEAR(percent_of_floor(f, 0.1), 29.69, 0.01);
  EXPECT_TRUE(std::isnan(percent_of_floor(f, 0)));
  // Ten thousand FP32 operations and a thousand SFU results a pixel: the SFU binds (16 a
  // clock against 256 FP32 operations).
  w.total = {1e4 * 1920 * 1080, 1e3 * 1920 * 1080};
  EXPECT_EQ(floor_of(w, h100()).binds, "sfu");
  w.total.sfu = 0;
  EXPECT_EQ(floor_of(w, h100()).binds, "fp32");
}

// Warps run their 32 lanes in lockstep: a warp spends what its busiest lane spends.
TEST(CountedWork, WarpTilesFollowTheBlockWidth) {
  EXPECT_EQ(warp_tile_of_block(8).label(), "8x4");  // the cuda block and the default work group
  EXPECT_EQ(warp_tile_of_block(16).label(), "16x2");
  EXPECT_EQ(warp_tile_of_block(32).label(), "32x1");
  EXPECT_EQ(warp_tile_of_block(64).label(), "32x1");  // a warp is 32 lanes of one row
  EXPECT_EQ(warp_tile_of_block(4).label(), "4x8");
}

TEST(CountedWork, AWarpSpendsWhatItsBusiestLaneSpends) {
  const Plan plan = make_plan(load_scene("scenes/poster/blobby.toml"));
  // 10 x 4 pixels in 8 x 4 warps: two warps, the second holding 8 pixels and 24 idle lanes.
  // First warp: 31 lanes of 10 evaluations and one of 40, no hit; second: 8 lanes of 5, one
  // of them a hit.
  Frame f(10, 4);
  f.steps.assign(40, 10);
  f.z.assign(40, kMiss);
  f.steps[3 * 10 + 7] = 40;  // in the first warp (x < 8)
  for (int y = 0; y < 4; ++y)
    for (int x = 8; x < 10; ++x) f.steps[size_t(y) * 10 + size_t(x)] = 5;
  f.z[9] = 1.f;  // x = 9, y = 0: the second warp
  const FrameWork w = count_frame_work(plan, f, ChannelSet::full, warp_tile_of_block(8));
  EXPECT_EQ(w.evaluations, 31 * 10 + 40 + 8 * 5);
  EXPECT_EQ(w.warp_lanes, 64);
  EXPECT_EQ(w.lockstep_evaluations, 32 * 40 + 32 * 5);
  EXPECT_EQ(w.lockstep_hits, 32);
  EXPECT_NEAR(w.lane_efficiency(), 390.0 / 1440.0, 1e-12);
  // Per lane the work of a pixel, an evaluation and a hit, as in the plain count (21 and 3 an
  // evaluation, 54 and 5 a pixel, 96 and 10 a hit: BlobbyMatchesTheHandCount).
  EXPECT_EQ(w.lockstep_total.fp32, 64 * 54 + 1440 * 21 + 32 * 96);
  EXPECT_EQ(w.lockstep_total.sfu, 64 * 5 + 1440 * 3 + 32 * 10);
  // The lockstep floor is never below the floor, and equals it where the arithmetic is the
  // same in every lane of a full warp.
  const WorkFloor floor = floor_of(w, h100());
  EXPECT_GT(floor.lockstep_ms, floor.floor_ms);
  EXPECT_EQ(floor.lockstep_binds, "sfu");
  EXPECT_NEAR(percent_of_lockstep_floor(floor, 2 * floor.lockstep_ms), 50, 1e-9);

  Frame even(8, 4);
  even.steps.assign(32, 12);
  even.z.assign(32, 1.f);
  const FrameWork e = count_frame_work(plan, even);
  EXPECT_EQ(e.lane_efficiency(), 1.0);
  EXPECT_EQ(e.lockstep_total.fp32, e.total.fp32);
  EXPECT_EQ(e.lockstep_total.sfu, e.total.sfu);
  // A 16-wide work group's warps are 16 x 2: the same frame is two warps of 16 lanes each.
  const FrameWork wide = count_frame_work(plan, even, ChannelSet::full, warp_tile_of_block(16));
  EXPECT_EQ(wide.warp_lanes, 64);
  EXPECT_NEAR(wide.lane_efficiency(), 0.5, 1e-12);
}

TEST(DevicePeaks, RatesComeFromTheComputeCapabilityTableAndAnUnlistedOneHasNone) {
  EXPECT_EQ(fp32_and_sfu_per_sm(8, 0)->fp32_lanes, 64);  // A100
  EXPECT_EQ(fp32_and_sfu_per_sm(8, 9)->fp32_lanes, 128);
  EXPECT_EQ(fp32_and_sfu_per_sm(9, 0)->sfu, 16);
  EXPECT_FALSE(fp32_and_sfu_per_sm(42, 0));
}

TEST(BenchFloor, RowsOnTheCardCarryTheFloorAndOthersSayWhyNot) {
  PathRegistry registry =
      testing::fake_registry({{"twin", {"NVIDIA H100 80GB HBM3/PCIe/SSE2", {}, false}}});
  registry.device_peaks = [](const PathOptions&) { return DevicePeaksOrWhy{h100(), ""}; };
  BenchSpec spec;
  spec.scenes = {"scenes/poster/torus.toml"};
  spec.paths = {"cpu", "twin"};
  spec.sizes = {{32, 18}};
  spec.request = RenderRequest{0, 2};
  spec.registry = registry;
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 2u);
  const BenchRow& cpu = result.rows[0];
  const BenchRow& twin = result.rows[1];
  ASSERT_EQ(twin.path, "twin");
  ASSERT_TRUE(cpu.work && twin.work);
  // The same algorithm counts the same work on every path.
  EXPECT_EQ(cpu.work->total.fp32, twin.work->total.fp32);
  EXPECT_GT(twin.work->evaluations, 0);
  // The torus's test is taylor: each path's counting frame says which evaluations were its
  // samples, priced at f with df/dt (31 operations against f's 14), the rest at f.
  ASSERT_TRUE(cpu.work->samples_counted() && twin.work->samples_counted());
  EXPECT_EQ(cpu.work->samples, twin.work->samples);
  EXPECT_GT(twin.work->samples, 0);
  EXPECT_LT(twin.work->samples, twin.work->evaluations);
  EXPECT_GT(twin.work->per_sample.fp32, twin.work->per_evaluation.fp32);
  EXPECT_FALSE(cpu.floor);
  EXPECT_EQ(cpu.floor_na,
            "cpu ran on " + cpu.device + ", not on NVIDIA H100 80GB HBM3 (whose peaks are known)");
  ASSERT_TRUE(twin.floor);
  EXPECT_EQ(twin.floor->binds, "bytes");  // 32x18 pixels of a few hundred operations each
  EXPECT_NEAR(twin.percent_of_floor, 100 * twin.floor->floor_ms / twin.gpu_ms.p50, 1e-9);
  // Both rows count the same warps (8 x 4, the cuda block's and the cpu's taken tile), and
  // only the card's row has a lockstep floor.
  EXPECT_EQ(cpu.work->lockstep_evaluations, twin.work->lockstep_evaluations);
  EXPECT_GE(twin.work->lockstep_evaluations, twin.work->evaluations);
  EXPECT_GE(twin.floor->lockstep_ms, twin.floor->floor_ms);
  EXPECT_NEAR(twin.percent_of_lockstep_floor, 100 * twin.floor->lockstep_ms / twin.gpu_ms.p50,
              1e-9);

  std::istringstream csv(bench_csv(result));
  std::string header, first, second;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  for (const char* column :
       {"fp32_ops", "sfu_ops", "bytes_written", "peak_fp32_tops", "peak_gb_s", "floor_ms",
        "floor_binds", "percent_of_floor", "warp_tile", "lane_efficiency", "lockstep_floor_ms",
        "lockstep_binds", "percent_of_lockstep_floor", "floor_na"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  EXPECT_NE(second.find(",bytes,"), std::string::npos) << second;
  EXPECT_NE(second.find(",66.9082,"), std::string::npos) << "the peak in T FP32 ops/s: " << second;
  EXPECT_NE(first.find("not on NVIDIA H100"), std::string::npos) << first;

  const nlohmann::json j = nlohmann::json::parse(bench_json(result, "d"));
  EXPECT_EQ(j.at("peaks").at("sm_count"), 132);
  EXPECT_TRUE(j.at("rows")[0].at("floor").is_null());
  EXPECT_EQ(j.at("rows")[1].at("floor").at("binds"), "bytes");
  EXPECT_EQ(j.at("rows")[1].at("work").at("evaluations"), twin.work->evaluations);
  EXPECT_EQ(j.at("rows")[1].at("work").at("samples"), twin.work->samples);
  EXPECT_EQ(j.at("rows")[1].at("work").at("warp_tile"), "8x4");
  EXPECT_EQ(j.at("rows")[1].at("floor").at("lockstep_floor_ms"), twin.floor->lockstep_ms);

  const std::string md = floor_markdown(result);
  EXPECT_NE(md.find("132 SMs at 1.980 GHz"), std::string::npos) << md;
  EXPECT_NE(md.find("n/a: cpu ran on " + cpu.device), std::string::npos) << md;
}

TEST(BenchFloor, WithoutACardEveryRowSaysWhyItHasNoFloor) {
  PathRegistry registry = testing::fake_registry({});
  registry.device_peaks = [](const PathOptions&) {
    return DevicePeaksOrWhy{std::nullopt,
                            "no CUDA device to read peaks from: libcuda.so.1 not found"};
  };
  BenchSpec spec;
  spec.scenes = {"scenes/poster/three-spheres.toml"};
  spec.paths = {"cpu"};
  spec.sizes = {{16, 9}};
  spec.registry = registry;
  const BenchResult result = run_bench_matrix(spec);
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_FALSE(result.rows[0].floor);
  EXPECT_EQ(result.rows[0].floor_na, "no CUDA device to read peaks from: libcuda.so.1 not found");
  EXPECT_NE(floor_markdown(result).find("No card's peaks: no CUDA device"), std::string::npos);
}

}  // namespace
}  // namespace isotrace
