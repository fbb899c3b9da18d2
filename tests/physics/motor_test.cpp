#include "physics/motor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace zt::phys {
namespace {

TEST(TrackMotor, UnloadedBeltReachesDutyTimesFreeSpeedWithItsTimeConstant) {
  desc::MotorDef def;  // 75:1, 0.65 m/s free, tau 0.05 s
  TrackMotor m(def, 0.01875);
  m.command(200);
  const double dt = 1e-4;
  for (int i = 0; i < 500; ++i) m.step(dt, 0.0);  // one time constant
  EXPECT_NEAR(m.beltSpeed(), 0.325 * (1 - std::exp(-1.0)), 0.002);
  for (int i = 0; i < 10000; ++i) m.step(dt, 0.0);
  EXPECT_NEAR(m.beltSpeed(), 0.325, 1e-4);
}

TEST(TrackMotor, CommandsBeyond400AreClamped) {
  desc::MotorDef def;
  TrackMotor m(def, 0.01875);
  m.command(1000);
  EXPECT_DOUBLE_EQ(m.duty(), 1.0);
  m.command(-401);
  EXPECT_DOUBLE_EQ(m.duty(), -1.0);
}

TEST(TrackMotor, LoadEqualToStallForceHoldsTheBelt) {
  desc::MotorDef def;
  TrackMotor m(def, 0.01875);
  m.command(400);
  for (int i = 0; i < 10000; ++i) m.step(1e-3, gearboxFor(75).stall_force);
  EXPECT_NEAR(m.beltSpeed(), 0.0, 1e-9);
}

TEST(TrackMotor, EncoderCounts12TimesRatioPerSprocketRevolution) {
  desc::MotorDef def;
  const double r = 0.01875;
  TrackMotor m(def, r);
  EXPECT_NEAR(m.countsPerMetre() * 2 * std::numbers::pi * r, 12 * 75.81, 1e-9);
}

TEST(TrackMotor, GearRatioSetsSpeedAndForce) {
  EXPECT_GT(gearboxFor(50).free_speed, gearboxFor(75).free_speed);
  EXPECT_GT(gearboxFor(75).free_speed, gearboxFor(100).free_speed);
  EXPECT_LT(gearboxFor(50).stall_force, gearboxFor(100).stall_force);
}

}  // namespace
}  // namespace zt::phys
