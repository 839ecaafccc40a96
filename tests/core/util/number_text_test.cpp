// The one number formatter (src/core/util/number_text.hpp), against printf
// and strtod as independent references.
#include "core/util/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

namespace mm {
namespace {

std::vector<double> samples() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> exp(-30, 30);
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           3.0,
                           -2.0,
                           0.1,
                           2.0944,
                           1e-7,
                           1e21,
                           123456789012.0,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::denorm_min()};
  for (int i = 0; i < 2000; ++i) v.push_back(std::ldexp(mant(rng), exp(rng)));
  return v;
}

TEST(NumberText, ShortestAndTomlFloatReadBackExactly) {
  for (double v : samples()) {
    for (NumberStyle s : {NumberStyle::Shortest, NumberStyle::TomlFloat}) {
      const std::string t = number_text(v, s);
      EXPECT_EQ(std::strtod(t.c_str(), nullptr), v) << t;
      EXPECT_EQ(std::signbit(std::strtod(t.c_str(), nullptr)), std::signbit(v)) << t;
    }
  }
}

TEST(NumberText, TomlFloatAlwaysReadsAsAFloat) {
  EXPECT_EQ(number_text(3.0, NumberStyle::TomlFloat), "3.0");
  EXPECT_EQ(number_text(-2.0, NumberStyle::TomlFloat), "-2.0");
  EXPECT_EQ(number_text(0.25, NumberStyle::TomlFloat), "0.25");
  EXPECT_EQ(number_text(1e21, NumberStyle::TomlFloat), "1e+21");
  EXPECT_EQ(number_text(3.0), "3");  // Shortest leaves it as people write it
  for (double v : samples()) {
    const std::string t = number_text(v, NumberStyle::TomlFloat);
    EXPECT_NE(t.find_first_of(".e"), std::string::npos) << t;
  }
}

TEST(NumberText, DigitStylesArePrintfsG) {
  for (double v : samples()) {
    char ref[64];
    std::snprintf(ref, sizeof ref, "%.10g", v);
    EXPECT_EQ(number_text(v, NumberStyle::Digits10), ref);
    std::snprintf(ref, sizeof ref, "%g", v);
    EXPECT_EQ(number_text(v, NumberStyle::Digits6), ref);
  }
}

TEST(NumberText, NonFiniteValuesAreSpelledAsInToml) {
  for (NumberStyle s : {NumberStyle::Shortest, NumberStyle::TomlFloat, NumberStyle::Digits10, NumberStyle::Digits6}) {
    EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN(), s), "nan");
    EXPECT_EQ(number_text(-std::numeric_limits<double>::quiet_NaN(), s), "nan");
    EXPECT_EQ(number_text(std::numeric_limits<double>::infinity(), s), "inf");
    EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity(), s), "-inf");
  }
}

TEST(NumberText, WriteNumberNeedsNoMoreThanItsBuffer) {
  char buf[32];
  const double longest = -std::numeric_limits<double>::denorm_min() * 3;  // -1.5e-323
  for (double v : {longest, -2.2250738585072014e-308, -1.7976931348623157e308}) {
    for (NumberStyle s : {NumberStyle::Shortest, NumberStyle::TomlFloat, NumberStyle::Digits10}) {
      const std::size_t n = write_number(buf, v, s);
      EXPECT_LE(n, sizeof buf);
      EXPECT_EQ(std::string(buf, n), number_text(v, s));
    }
  }
}

}  // namespace
}  // namespace mm
