// control's name lists: each name parses to what it names and back, the short forms parse to
// their cost, and the parsers' errors list exactly these names.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "graspkit/control/grasp_sim.hpp"
#include "graspkit/control/image_cost.hpp"
#include "graspkit/control/positioning.hpp"
#include "graspkit/control/scenario.hpp"
#include "graspkit/models/error.hpp"

namespace graspkit::control {
namespace {

TEST(ControlNames, IntegratorsRoundTrip) {
  EXPECT_EQ(IntegratorNames(), (NameList{"bdf", "adams", "erk", "rk4"}));
  for (const auto& n : IntegratorNames()) EXPECT_EQ(IntegratorName(IntegratorFromName(n)), n);
  try {
    IntegratorFromName("euler");
    ADD_FAILURE() << "euler accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown integrator 'euler' (expected bdf, adams, erk or rk4)");
  }
}

TEST(ControlNames, CostsRoundTripAndTheShortFormsParseToTheirCost) {
  EXPECT_EQ(CostKindNames(),
            (NameList{"centering", "illustrative", "ssd", "combined", "dots", "points", "moments"}));
  std::set<CostKind> kinds;
  for (const auto& n : CostKindNames()) {
    EXPECT_EQ(CostKindName(ParseCostKind(n)), n);
    kinds.insert(ParseCostKind(n));
  }
  EXPECT_EQ(kinds.size(), CostKindNames().size());  // no two names for one cost
  EXPECT_EQ(CostKindSpellings(), (NameList{"centering", "illustrative", "ill", "ssd", "combined", "cmb",
                                           "dots", "points", "moments"}));
  EXPECT_EQ(ParseCostKind("ill"), CostKind::kIllustrative);
  EXPECT_EQ(ParseCostKind("cmb"), CostKind::kCombined);
  EXPECT_EQ(CostKindName(CostKind::kCombined), "combined");  // the name, not the short form
}

TEST(ControlNames, StrategiesRoundTrip) {
  EXPECT_EQ(StrategyNames(), (NameList{"S", "M", "Si", "Mi", "GN", "H", "Hi", "B", "MB", "MiB"}));
  for (const auto& n : StrategyNames()) EXPECT_EQ(ParseStrategy(n).name, n);
  // The table's flags (§4.3: "i" = with the centering loop; B = the servo alone).
  EXPECT_TRUE(ParseStrategy("Mi").centering);
  EXPECT_FALSE(ParseStrategy("M").centering);
  EXPECT_FALSE(ParseStrategy("B").simplex);
  EXPECT_TRUE(ParseStrategy("B").servo);
  EXPECT_TRUE(ParseStrategy("MiB").simplex && ParseStrategy("MiB").servo && ParseStrategy("MiB").centering);
  EXPECT_EQ(ParseStrategy("GN").method, optim::Method::kGaussNewton);
}

TEST(ControlNames, ScenarioPadsAreTheModelsPadsAndModel) {
  EXPECT_EQ(ScenarioPadNames(), (NameList{"acrylic", "rubber", "gel", "model"}));
  for (const auto& n : ScenarioPadNames()) EXPECT_TRUE(IsPadName(n)) << n;
  EXPECT_FALSE(IsPadName("velvet"));
  EXPECT_EQ(PadNameList(), "acrylic, rubber, gel or model");
  Scenario s;
  s.pad2 = "velvet";
  std::string why, field;
  EXPECT_FALSE(s.IsValid(&why, &field));
  EXPECT_EQ(field, "pads.finger2");
  EXPECT_EQ(why, "pads.finger2: 'velvet' unknown (acrylic, rubber, gel or model)");
}

}  // namespace
}  // namespace graspkit::control
