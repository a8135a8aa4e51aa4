// The name lists behind the parsers (graspkit/models/names.hpp): joining, membership, and the
// models' own lists (pads, robust losses), each accepted by the parser it stands for.
#include "graspkit/models/names.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "graspkit/models/finger.hpp"
#include "graspkit/models/identify.hpp"

namespace graspkit {
namespace {

TEST(Names, JoinAndMembership) {
  const NameList abc = {"a", "b", "c"};
  EXPECT_EQ(JoinNames(abc), "a, b, c");
  EXPECT_EQ(JoinNames(abc, " | "), "a | b | c");
  EXPECT_EQ(JoinNames(abc, ", ", " or "), "a, b or c");
  EXPECT_EQ(JoinNames({"x", "y"}, ", ", " or "), "x or y");
  EXPECT_EQ(JoinNames({"x"}, ", ", " or "), "x");
  EXPECT_EQ(JoinNames({}), "");
  EXPECT_TRUE(IsOneOf(abc, "b"));
  EXPECT_FALSE(IsOneOf(abc, "B"));  // exact, as the parsers compare
  EXPECT_FALSE(IsOneOf(abc, ""));
}

TEST(Names, EveryPadNameIsAPadAndTheErrorListsThem) {
  EXPECT_EQ(models::PadNames(), (NameList{"acrylic", "rubber", "gel"}));
  for (const auto& n : models::PadNames()) EXPECT_EQ(models::PadByName(n).material, n);
  // Fig. 6.4's order: stiffness falls from bare acrylic to the gel sack.
  EXPECT_GT(models::PadByName("acrylic").k_N_per_m_n, models::PadByName("rubber").k_N_per_m_n);
  EXPECT_GT(models::PadByName("rubber").k_N_per_m_n, models::PadByName("gel").k_N_per_m_n);
  try {
    models::PadByName("felt");
    ADD_FAILURE() << "felt accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown pad material 'felt' (expected acrylic, rubber or gel)");
  }
}

TEST(Names, EveryLossNameIsAcceptedAndNoOther) {
  EXPECT_EQ(models::LossNames(), (NameList{"none", "huber", "cauchy"}));
  models::IdentifyOptions o;
  std::string why;
  for (const auto& n : models::LossNames()) {
    o.loss = n;
    EXPECT_TRUE(o.Validate(&why)) << n << ": " << why;
  }
  o.loss = "tukey";
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_EQ(why, "loss must be none, huber or cauchy");
}

}  // namespace
}  // namespace graspkit
