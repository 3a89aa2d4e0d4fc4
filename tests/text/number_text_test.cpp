// Numbers in messages read as a person writes them, and always read back as the same double.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/text/number_text.h"

namespace isotrace {
namespace {

TEST(NumberText, WholeNumbersAreWrittenAsIntegersNotInScientificNotation) {
  EXPECT_EQ(number_text(10.0), "10");  // %.1g gave "1e+01"
  EXPECT_EQ(number_text(1920.0), "1920");
  EXPECT_EQ(number_text(16384.0), "16384");
  EXPECT_EQ(number_text(33554432.0), "33554432");
  EXPECT_EQ(number_text(1000000.0), "1000000");
  EXPECT_EQ(number_text(0.0), "0");
  EXPECT_EQ(number_text(-3.0), "-3");
}

TEST(NumberText, FractionsAreShortAndExact) {
  EXPECT_EQ(number_text(0.5), "0.5");
  EXPECT_EQ(number_text(0.3), "0.3");
  EXPECT_EQ(number_text(12.25), "12.25");
  EXPECT_EQ(number_text(0.0001), "0.0001");
  EXPECT_EQ(number_text(1.0 / 3.0), "0.3333333333333333");
}

TEST(NumberText, VeryLargeAndVerySmallNumbersUseAnExponentWithoutPlusOrPadding) {
  EXPECT_EQ(number_text(DBL_MAX), "1.7976931348623157e308");  // std::to_string: 309 digits
  EXPECT_EQ(number_text(-DBL_MAX), "-1.7976931348623157e308");
  EXPECT_EQ(number_text(DBL_MIN), "2.2250738585072014e-308");
  EXPECT_EQ(number_text(1e-5), "1e-5");
  EXPECT_EQ(number_text(2.5e-7), "2.5e-7");
  EXPECT_EQ(number_text(1e7), "1e7");
  EXPECT_EQ(number_text(1.5e10), "1.5e10");
  EXPECT_EQ(number_text(1e300), "1e300");
}

TEST(NumberText, NonFiniteValuesAndNegativeZeroAreNamed) {
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(number_text(-0.0), "-0");
}

TEST(NumberText, EveryTextReadsBackAsTheSameDouble) {
  const double values[] = {0.1 + 0.2, 1e-310, 5e-324, 123456789.125, 9007199254740993.0,
                           1e15,      1e16,   1e21,   0.000123456,   std::nextafter(1.0, 2.0)};
  for (double v : values) {
    const std::string text = number_text(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_EQ(text.find('+'), std::string::npos) << text;
    EXPECT_LE(text.size(), 24u) << text;
  }
}

}  // namespace
}  // namespace isotrace
