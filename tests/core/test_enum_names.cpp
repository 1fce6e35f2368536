#include <gtest/gtest.h>

#include "expect_input_error.hpp"
#include "mlei/core/enum_names.hpp"

using namespace mlei;

namespace {
enum class Colour { kRed, kGreen, kBlue };
constexpr NameTable<Colour, 4> kColours{
    {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kGreen, "vert"}, {Colour::kBlue, "blue"}}};
}  // namespace

TEST(EnumNames, ParseAndNameAreOneTable) {
  for (Colour c : {Colour::kRed, Colour::kGreen, Colour::kBlue})
    EXPECT_EQ(parse_name(kColours, name_of(kColours, c), "colour"), c);
  EXPECT_EQ(parse_name(kColours, "vert", "colour"), Colour::kGreen);  // an alias is read
  EXPECT_EQ(name_of(kColours, Colour::kGreen), "green");              // and the first name written
  // The error lists one name per value, aliases left out.
  mlei::test::expect_input_error([] { parse_name(kColours, "Red", "colour"); },
                                 "unknown colour 'Red' (expected red, green or blue)");
  constexpr NameTable<Colour, 1> one{{{Colour::kRed, "red"}}};
  mlei::test::expect_input_error([&] { parse_name(one, "", "colour"); }, "unknown colour '' (expected red)");
  EXPECT_EQ(name_of(one, Colour::kBlue), "?");
}
