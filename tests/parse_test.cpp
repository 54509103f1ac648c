// The parsers of outside text (apps/armkin/parse.cpp): number lists, --direction, --seed, and the
// readable number format.
#include "parse.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "armkin/error.hpp"
#include "error_of.hpp"

namespace armkin::cli {
namespace {

using test::error_of;

TEST(Parse, Numbers) {
  EXPECT_EQ(parse_numbers("0.2, 0,-1e-3", "--target", 3), (std::vector<double>{0.2, 0, -1e-3}));
  EXPECT_EQ(parse_numbers("0x1p-2", "--eps"), (std::vector<double>{0.25}));
  EXPECT_EQ(error_of([] { parse_numbers("", "--target"); }), "--target needs at least one number, got an empty list");
  EXPECT_EQ(error_of([] { parse_numbers("1,,2", "--eps"); }),
            "--eps: '' is not a number (an empty entry in '1,,2')");
  EXPECT_EQ(error_of([] { parse_numbers("nan", "--eps"); }), "--eps: 'nan' is not a finite number");
  EXPECT_EQ(error_of([] { parse_numbers("1e999", "--eps"); }), "--eps: '1e999' is not a finite number");
  EXPECT_EQ(error_of([] { parse_numbers("-infinity", "--eps"); }), "--eps: '-infinity' is not a finite number");
  EXPECT_EQ(error_of([] { parse_numbers("1,2", "--target", 3); }), "--target needs 3 numbers, got 2");
  EXPECT_EQ(error_of([] { parse_numbers(std::string("1\n2"), "--from"); }), "--from: '1?2' is not a number");
  EXPECT_EQ(error_of([] { parse_numbers(std::string("1\0", 2), "--from"); }), "--from: '1?' is not a number");
  std::string many = "1";
  for (int i = 0; i < 1000; ++i) many += ",1";
  EXPECT_EQ(error_of([&] { parse_numbers(many, "--kp-list"); }), "--kp-list takes at most 1000 numbers, got 1001");
  // Tiny values that underflow are numbers (ERANGE with |v| <= 1); an overflow is not.
  EXPECT_EQ(parse_numbers("1e-320", "--eps")[0], 1e-320);
}

TEST(Parse, Direction) {
  const auto d = parse_direction("z:1e300,1e300,0");
  EXPECT_EQ(d.axis, 2);
  Vec3 u;
  ASSERT_TRUE(normalized(d.direction_W, u));
  EXPECT_NEAR(u[0], std::sqrt(0.5), 2.3e-16);
  EXPECT_NEAR(u[1], std::sqrt(0.5), 2.3e-16);
  EXPECT_EQ(u[2], 0);
  EXPECT_EQ(parse_direction("x:1e-300,0,0").axis, 0);
  EXPECT_EQ(error_of([] { parse_direction("z:0,0,0"); }), "--direction must not be the zero vector");
  EXPECT_EQ(error_of([] { parse_direction("w:0,0,1"); }), "unknown axis 'w' in --direction; axes: x, y, z");
  EXPECT_EQ(error_of([] { parse_direction("0,0,1"); }), "--direction takes AXIS:DX,DY,DZ (axis x, y or z), got '0,0,1'");
  EXPECT_EQ(error_of([] { parse_direction("z:0,0"); }), "--direction needs 3 numbers, got 2");
}

TEST(Parse, Seed) {
  EXPECT_EQ(parse_seed("0"), 0u);
  EXPECT_EQ(parse_seed("18446744073709551615"), 18446744073709551615ULL);
  const std::string msg = "--seed must be a whole number from 0 to 18446744073709551615, got ";
  EXPECT_EQ(error_of([] { parse_seed("18446744073709551616"); }), msg + "'18446744073709551616'");
  EXPECT_EQ(error_of([] { parse_seed("99999999999999999999999"); }), msg + "'99999999999999999999999'");
  EXPECT_EQ(error_of([] { parse_seed("-1"); }), msg + "'-1'");
  EXPECT_EQ(error_of([] { parse_seed(""); }), msg + "''");
  EXPECT_EQ(error_of([] { parse_seed("1e3"); }), msg + "'1e3'");
}

}  // namespace
}  // namespace armkin::cli
