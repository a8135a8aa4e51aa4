#include "graspkit/control/pid.hpp"

#include <gtest/gtest.h>

namespace graspkit::control {
namespace {

TEST(Pid, ProportionalAndIntegralMatchTheDifferenceEquation) {
  Pid pid({2.0, 10.0, 0.0}, 0.01, 100.0);
  // e = 1 each tick: u_k = kp e + ki T k e.
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(pid.Update(1.0, 0.0), 2.0 + 10.0 * 0.01 * k, 1e-12);
}

TEST(Pid, DerivativeActsOnTheMeasurementOnly) {
  Pid pid({0.0, 0.0, 1.0}, 0.01, 100.0);
  EXPECT_EQ(pid.Update(0.0, 0.0), 0.0);
  // A set-point step gives no derivative kick ...
  EXPECT_EQ(pid.Update(5.0, 0.0), 0.0);
  // ... a measurement change does: −kd Δy / T.
  EXPECT_NEAR(pid.Update(5.0, 0.01), -1.0, 1e-12);
}

TEST(Pid, IntegratorDoesNotWindUpWhileSaturated) {
  Pid pid({1.0, 100.0, 0.0}, 0.01, 1.0);
  for (int k = 0; k < 1000; ++k) EXPECT_LE(pid.Update(10.0, 0.0), 1.0);
  // Conditional integration kept the integral bounded: the output leaves saturation as soon as
  // the error reverses, instead of after a long unwinding.
  EXPECT_LT(pid.integrator(), 1.0 + 1e-9);
  EXPECT_LT(pid.Update(-0.5, 0.0), 1.0);
}

}  // namespace
}  // namespace graspkit::control
