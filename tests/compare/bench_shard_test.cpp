// `bench --shard i/n` and `bench-merge`: the slices of a matrix, each written to its own JSON
// and read back, merge into the rows an unsliced run gives (times aside: those are measured
// afresh); bad shard specs and slices that do not belong together are refused by name.
#include <gtest/gtest.h>

#include <sstream>

#include "common/error.h"
#include "compare/harness/bench_matrix.h"
#include "compare/harness/bench_merge.h"
#include "compare/report/bench_input.h"
#include "compare/report/bench_output.h"
#include "fake_paths.h"

namespace isotrace {
namespace {

BenchSpec small_matrix(const PathRegistry& registry) {
  BenchSpec spec;
  spec.scenes = {"scenes/poster/torus.toml", "scenes/poster/three-spheres.toml"};
  spec.paths = {"cpu", "twin"};
  spec.tests = {"sign", "taylor"};
  spec.refiners = {"bisection", "ridders"};
  spec.sizes = {{24, 12}};
  spec.request = RenderRequest{0, 2};
  spec.registry = registry;
  return spec;
}

// The CSV with every measured time emptied: what must agree between runs.
std::string csv_without_times(const BenchResult& result) {
  std::istringstream in(bench_csv(result));
  std::string line, out;
  std::getline(in, line);
  const std::vector<std::string>& columns = bench_csv_columns();
  auto is_time = [](const std::string& c) {
    return (c.rfind("gpu_", 0) == 0 && c != "gpu_time_na") || c.rfind("wall_", 0) == 0 ||
           c.rfind("fps_", 0) == 0 || c == "percent_of_floor" || c == "back_to_back_ms" ||
           c == "empty_kernel_ms";
  };
  out += line + "\n";
  while (std::getline(in, line)) {
    // No field of these rows is quoted but the device, which has no time in it.
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      if (ch == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += ch;
      }
    }
    fields.push_back(field);
    for (size_t i = 0; i < fields.size() && i < columns.size(); ++i)
      if (is_time(columns[i])) fields[i].clear();
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
    out += "\n";
  }
  return out;
}

BenchSlice slice_of(BenchSpec spec, int index, int count) {
  spec.shard = Shard{index, count};
  const BenchResult result = run_bench_matrix(spec);
  // Through the file format, as bench-merge meets it.
  const std::string file = "slice" + std::to_string(index) + ".json";
  return {file, bench_result_from_json(bench_json(result, "d"), file)};
}

std::string merge_error(const std::vector<BenchSlice>& slices) {
  try {
    merge_bench_slices(slices);
  } catch (const Error& e) {
    return e.format();
  }
  return "";
}

TEST(BenchShard, MergedSlicesGiveTheUnslicedRunsRowsTimesAside) {
  const PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, false}}});
  const BenchSpec spec = small_matrix(registry);
  const BenchResult whole = run_bench_matrix(spec);
  ASSERT_EQ(whole.rows.size(), 16u);  // 2 scenes x 2 tests x 2 refiners x 2 paths
  for (int count : {1, 3, 8}) {
    std::vector<BenchSlice> slices;
    size_t rows = 0;
    for (int i = count; i >= 1; --i) {  // in any order
      slices.push_back(slice_of(spec, i, count));
      rows += slices.back().result.rows.size();
    }
    EXPECT_EQ(rows, whole.rows.size()) << "every row in exactly one of " << count << " slices";
    const BenchResult merged = merge_bench_slices(slices);
    EXPECT_FALSE(merged.shard);
    EXPECT_EQ(merged.matrix_key, whole.matrix_key);
    EXPECT_EQ(csv_without_times(merged), csv_without_times(whole)) << count << " slices";
    for (size_t r = 0; r < merged.rows.size(); ++r) {
      EXPECT_EQ(merged.rows[r].cell, whole.rows[r].cell);
      EXPECT_EQ(merged.rows[r].evals_per_pixel, whole.rows[r].evals_per_pixel);
      EXPECT_EQ(merged.rows[r].gpu_ms.n, whole.rows[r].gpu_ms.n);
    }
  }
}

TEST(BenchShard, TheFileFormatReadsBackToTheSameFiles) {
  const PathRegistry registry = testing::fake_registry({{"twin", {"Fake twin", {}, false}}});
  BenchSpec spec = small_matrix(registry);
  spec.scenes = {"scenes/poster/torus.toml"};
  spec.path_options.cuda_libm = codegen::CudaLibm::inline_calls;  // not the default
  spec.path_options.cuda_occupancy = 24;                          // nor this
  const BenchResult result = run_bench_matrix(spec);
  const BenchResult read = bench_result_from_json(bench_json(result, "d"), "x.json");
  EXPECT_EQ(read.path_options.cuda_libm, codegen::CudaLibm::inline_calls);
  EXPECT_EQ(read.path_options.cuda_occupancy, 24);
  EXPECT_EQ(bench_csv(read), bench_csv(result));
  EXPECT_EQ(bench_json(read, "d"), bench_json(result, "d"));
}

TEST(BenchShard, BadShardSpecsAreRefusedWithTheExpectedForm) {
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "1/", "/2", "2", "-1/2", "1/2/3", " 1/2"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad << " was taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.format(), std::string("--shard: expected i/n, the i-th of n slices with 1 <= i "
                                        "<= n (2/4), got '") +
                                bad + "'");
    }
  }
  EXPECT_EQ(parse_shard("3/4").index, 3);
  const PathRegistry registry = testing::fake_registry({});
  BenchSpec spec = small_matrix(registry);
  spec.paths = {"cpu"};
  spec.scenes = {"scenes/poster/torus.toml"};
  spec.shard = Shard{1, 5};  // four cells
  try {
    run_bench_matrix(spec);
    ADD_FAILURE() << "five slices of four cells";
  } catch (const Error& e) {
    EXPECT_EQ(e.format(), "--shard: --shard 1/5: the matrix has 4 cells, so at most 4 slices");
  }
}

TEST(BenchShard, SlicesThatDoNotBelongTogetherAreRefused) {
  const PathRegistry registry = testing::fake_registry({});
  BenchSpec spec = small_matrix(registry);
  spec.paths = {"cpu"};
  spec.scenes = {"scenes/poster/three-spheres.toml"};
  const BenchSlice one = slice_of(spec, 1, 2), two = slice_of(spec, 2, 2);
  EXPECT_EQ(merge_error({one}), "slices: slices missing: 2/2");
  EXPECT_EQ(merge_error({one, one, two}),
            "slice1.json: shard: slice 1/2 is given twice (also slice1.json)");
  const BenchSlice of_three = slice_of(spec, 2, 3);
  EXPECT_EQ(merge_error({one, of_three}),
            "slice2.json: shard: slice 2/3 is of another split than slice1.json's 1/2");
  BenchSpec more_frames = spec;
  more_frames.request.frames = 3;
  const BenchSlice other = slice_of(more_frames, 2, 2);
  EXPECT_NE(merge_error({one, other}).find("slice2.json: matrix: a slice of another matrix"),
            std::string::npos);
  BenchSpec inlined = spec;
  inlined.path_options.cuda_libm = codegen::CudaLibm::inline_calls;
  EXPECT_NE(merge_error({one, slice_of(inlined, 2, 2)}).find("a slice of another matrix"),
            std::string::npos)
      << "--cuda-libm is part of the matrix";
  BenchSpec occupied = spec;
  occupied.path_options.cuda_occupancy = 16;
  EXPECT_NE(merge_error({one, slice_of(occupied, 2, 2)}).find("a slice of another matrix"),
            std::string::npos)
      << "--cuda-occupancy is part of the matrix";
  BenchSlice unsliced{"whole.json", run_bench_matrix(spec)};
  EXPECT_EQ(merge_error({unsliced}),
            "whole.json: shard: not a slice: this bench ran unsharded (no --shard)");
  BenchSlice moved = two;
  moved.result.rows.front().cell = 0;  // a cell of slice 1
  EXPECT_EQ(merge_error({one, moved}),
            "slice2.json: rows: row of cell 0 does not belong to slice 2/2");
}

TEST(BenchShard, AFileThatIsNoBenchJsonIsRefusedByKey) {
  try {
    bench_result_from_json("{\"baseline\": \"cpu\"}", "odd.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.format(), "odd.json: request: not a bench JSON of this isotrace: missing");
  }
  try {
    bench_result_from_json("[1,", "cut.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(e.format().find("cut.json: not JSON"), std::string::npos) << e.format();
  }
}

}  // namespace
}  // namespace isotrace
