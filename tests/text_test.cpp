// The one number formatter and the enum-name tables (armkin/text.hpp), against printf's own text.
#include "armkin/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "armkin/error.hpp"
#include "armkin/ik.hpp"

namespace armkin {
namespace {

TEST(Text, NumbersPrintAsPrintfDoes) {
  EXPECT_EQ(format_g(1e-5), "1e-05");
  EXPECT_EQ(format_g(-0.01), "-0.01");
  EXPECT_EQ(format_g(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(number_text(2.5e-300), "2.5e-300");
  EXPECT_EQ(format_fixed(0.125, 2), "0.12");  // printf rounds the exact binary value half to even
  EXPECT_EQ(format_sci(-1234.5, 2), "-1.23e+03");
  EXPECT_EQ(format_number("%.1f mm", 19.94), "19.9 mm");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 3), "inf");
  // Longer than the stack buffer: 1e300 in fixed form has 301 digits before the point.
  const std::string big = format_fixed(1e300, 1);
  EXPECT_EQ(big.size(), 303u);
  EXPECT_EQ(big.substr(0, 4), "1000");
  EXPECT_EQ(big.substr(big.size() - 2), ".0");
}

// Messages keep the digits that tell a number from its limit: the shortest text that reads back.
TEST(Text, MessageNumbersAreShortestRoundTrip) {
  EXPECT_EQ(number_text(1.6900001), "1.6900001");  // %g said 1.69, beside a limit of 1.69
  EXPECT_EQ(number_text(1.69), "1.69");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(-0.01), "-0.01");
  EXPECT_EQ(number_text(0), "0");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(number_text(1234567), "1234567");
  EXPECT_EQ(number_text(1e-4), "0.0001");  // laid out as %g, not to_chars' 1e-04
  EXPECT_EQ(number_text(1000), "1000");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  EXPECT_EQ(number_text(1e6), "1e+06");
  EXPECT_EQ(number_text(std::nextafter(1.0, 2.0)), "1.0000000000000002");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(number_text(std::nan("")), "nan");
  for (double v : {1.6900001, 0.1 + 0.2, 5e-324, 1.7976931348623157e308, -123.456e-7})
    EXPECT_EQ(std::strtod(number_text(v).c_str(), nullptr), v) << number_text(v);
}

enum class Colour { kRed, kGreen, kBlue };
constexpr EnumName<Colour> kColours[] = {{Colour::kRed, "red"}, {Colour::kGreen, "green", "the grass"}};

// The tables' fixed, readable numbers, and their millimetres.
TEST(Text, ReadableNumbers) {
  EXPECT_EQ(format_readable(0.2), "0.2000");
  EXPECT_EQ(format_readable(0), "0.0000");
  EXPECT_EQ(format_readable(-123456.7, 1), "-123456.7");
  EXPECT_EQ(format_readable(1e300), "1.0000e+300");
  EXPECT_EQ(format_readable(1e-7), "1.0000e-07");
  EXPECT_EQ(format_readable(NAN), "nan");
  EXPECT_EQ(format_readable(-INFINITY), "-inf");
  EXPECT_LE(format_readable(-1.7e308).size(), 12u);
  EXPECT_EQ(format_mm(0.00022), "0.22 mm");
  EXPECT_EQ(format_mm(0.0123456, 4), "12.3456 mm");
}

TEST(Text, EnumNamesComeFromOneTable) {
  EXPECT_STREQ(name_of(kColours, Colour::kGreen), "green");
  EXPECT_STREQ(name_of(kColours, Colour::kBlue), "?");  // not in the table
  EXPECT_EQ(parse_name(kColours, "red", "colour", "colours"), Colour::kRed);
  try {
    parse_name(kColours, "blue", "colour", "colours");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'blue'; colours: red, green (the grass)");
  }
  // A real table: every IK method parses back from its printed name.
  for (IkMethod m : {IkMethod::kDefault, IkMethod::kDls}) EXPECT_EQ(parse_ik_method(to_string(m)), m);
  EXPECT_THROW(parse_ik_method("lm"), InputError);
}

}  // namespace
}  // namespace armkin
