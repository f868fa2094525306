#include "core/config/number_field.hpp"

#include <string>

#include <gtest/gtest.h>

namespace aar {
namespace {

TEST(ParseFiniteNumber, TakesAWholeFieldThatSpellsAFiniteNumber) {
  double v = 0.0;
  std::string why;
  EXPECT_TRUE(ParseFiniteNumber("-3000", v, why));
  EXPECT_EQ(v, -3000.0);
  EXPECT_TRUE(ParseFiniteNumber("2.5e-3", v, why));
  EXPECT_EQ(v, 2.5e-3);
  EXPECT_TRUE(ParseFiniteNumber("1e-400", v, why));  // underflow: accepted, ~0
  EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(why.empty());
}

TEST(ParseFiniteNumber, NamesTheFieldThatIsNotOne) {
  double v = 0.0;
  std::string why;
  for (const char* token : {"", "x", "1.5m", "1,5", " "}) {
    EXPECT_FALSE(ParseFiniteNumber(token, v, why)) << token;
    EXPECT_EQ(why, std::string("'") + token + "' is not a number");
  }
  for (const char* token : {"nan", "inf", "-inf", "1e999"}) {
    EXPECT_FALSE(ParseFiniteNumber(token, v, why)) << token;
    EXPECT_EQ(why, std::string("non-finite value '") + token + "'");
  }
}

}  // namespace
}  // namespace aar
