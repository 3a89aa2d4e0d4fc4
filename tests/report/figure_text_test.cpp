// The figures are drawn by the project's own SVG writer (no plotting
// dependency for the installed binary), so this test holds it to what a plotting library
// would give for free: every label inside the canvas, measured with the font's metrics, at any
// number of series and any length of name; and each series named by its path.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/report/svg_plot.h"
#include "svg_text_boxes.h"
#include "tests/compare/xml_check.h"

namespace isotrace {
namespace {

std::vector<double> times(double median, double spread, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(median * (1 + spread * std::sin(1.7 * i)));
  return v;
}

const std::string kLongDevice =
    "NVIDIA GeForce RTX 4090 Laptop GPU/PCIe/SSE2 with a vendor string that runs on and on for "
    "two hundred characters, as some drivers' renderer strings do, naming firmware and board";
const std::string kUnbrokenDevice(150, 'X');

TEST(FigureText, TimeCdfKeepsEveryLabelOnTheCanvasForAnyNumberOfPathsAndNameLength) {
  for (size_t n : {1u, 3u, 5u, 9u, 16u})
    for (const std::string& device : {std::string("llvmpipe"), kLongDevice, kUnbrokenDevice}) {
      std::vector<TimeSeries> series;
      for (size_t i = 0; i < n; ++i)
        series.push_back({"path-" + std::to_string(i), device,
                          times(std::pow(10.0, double(i % 6) - 2), 0.2, 20),
                          i == 1 ? "llvmpipe runs the fragment work at the flush, after the GL "
                                   "timer query ends, so the GPU time does not bracket the frame"
                                 : ""});
      const std::string svg = svg_time_cdf("torus 1280x720: GPU time per frame", series,
                                           "GPU time per frame (ms)", "ms");
      EXPECT_EQ(testing::xml_problem(svg), "");
      EXPECT_EQ(testing::clipped_text(svg), "")
          << n << " paths, device " << device.size() << " chars";
      for (const TimeSeries& s : series)
        EXPECT_NE(svg.find(">" + s.name + ": "), std::string::npos) << s.name;
    }
}

TEST(FigureText, TimeCdfOfDegenerateSamplesStillDrawsInsideItsCanvas) {
  const std::vector<std::vector<TimeSeries>> cases = {
      {{"cpu", "host", {5.0}, ""}},                        // one frame
      {{"cpu", "host", {2.0, 2.0, 2.0}, ""}},              // all equal
      {{"cpu", "host", {}, ""}},                           // none
      {{"glsl", "llvmpipe", {1.0}, "not bracketed"}},      // only an n/a path
      {{"cpu", "host", {12345.0, 23456.0, 99999.0}, ""}},  // wide tick labels
  };
  for (const auto& series : cases) {
    const std::string svg = svg_time_cdf("t", series, "wall time per frame (ms)", "ms");
    EXPECT_EQ(testing::xml_problem(svg), "");
    EXPECT_EQ(testing::clipped_text(svg), "") << series[0].values.size();
  }
}

TEST(FigureText, TimeCdfMarksTheMedianAndTheP95OfEveryCurve) {
  const std::string svg = svg_time_cdf(
      "t", {{"cpu", "host", times(10, 0.1, 21), ""}, {"glsl", "gl", times(1, 0.1, 21), ""}},
      "GPU time per frame (ms)", "ms");
  EXPECT_NE(svg.find(">median</text>"), std::string::npos);
  EXPECT_NE(svg.find(">p95</text>"), std::string::npos);
  EXPECT_NE(svg.find(">cpu: median "), std::string::npos);
  EXPECT_NE(svg.find(", p95 "), std::string::npos);
  EXPECT_NE(svg.find("(ms)"), std::string::npos) << "the axis says its unit";
}

TEST(FigureText, CurvesKeepEveryLabelOnTheCanvasForManyAndLongSeriesNames) {
  for (size_t n : {1u, 4u, 12u, 30u})
    for (bool log : {false, true}) {
      std::vector<Curve> curves;
      for (size_t i = 0; i < n; ++i) {
        Curve c{(i % 2 ? kLongDevice.substr(0, 80) : "cpu taylor+ridders") + std::to_string(i),
                {0.0, 10.0 * double(i + 1), 1000.0 * double(i + 1)},
                {123456.0, 0.5, 1e-3 * double(i + 1)},
                {"0.05*", "0.1", "0.4"}};
        curves.push_back(c);
      }
      Axes axes{"wrong pixels (pixels of 230400 certified)",
                "GPU time per frame, median (ms), a label longer than the plot is high, so that "
                "it has to shrink to fit the canvas",
                log, log, log};
      const std::string svg = svg_curves(
          "torus 1280x720 on cpu, glsl, glsl-compute: labels are the step, * on the Pareto front",
          curves, axes);
      EXPECT_EQ(testing::xml_problem(svg), "");
      EXPECT_EQ(testing::clipped_text(svg), "") << n << " curves, log " << log;
    }
}

TEST(FigureText, TheMeasureFindsALabelThatLeavesTheCanvas) {
  const std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50\" viewBox=\"0 0 100 "
      "50\"><text x=\"90\" y=\"20\" font-size=\"12\" text-anchor=\"start\">glsl-compute</text>"
      "<text transform=\"translate(10,25) rotate(-90)\" font-size=\"12\" "
      "text-anchor=\"middle\">a long rotated label</text></svg>";
  const std::string clipped = testing::clipped_text(svg);
  EXPECT_NE(clipped.find("\"glsl-compute\""), std::string::npos) << clipped;
  EXPECT_NE(clipped.find("\"a long rotated label\""), std::string::npos) << clipped;
}

}  // namespace
}  // namespace isotrace
