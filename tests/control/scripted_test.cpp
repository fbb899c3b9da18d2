#include "control/scripted.hpp"

#include <gtest/gtest.h>

namespace zt::ctl {
namespace {

Readings at(double time) {
  Readings readings;
  readings.time = time;
  readings.dt = 0.01;
  return readings;
}

ScriptedParams threeSteps() {
  ScriptedParams params;
  params.steps = {{.t = 1.0, .left = 100, .right = 100},
                  {.t = 2.5, .left = -200, .right = 200},
                  {.t = 4.0, .left = 0, .right = 0}};
  return params;
}

TEST(ScriptedController, ScriptedControllerHoldsEachStepUntilTheNext) {
  ScriptedController controller(threeSteps());
  for (int k = 100; k <= 600; ++k) {
    const double t = 0.01 * k;
    const MotorCommand command = controller.update(at(t));
    std::int16_t left = 0;
    std::int16_t right = 0;
    if (t >= 4.0) {
      left = 0;
      right = 0;
    } else if (t >= 2.5) {
      left = -200;
      right = 200;
    } else {
      left = 100;
      right = 100;
    }
    ASSERT_EQ(command.left, left) << "t = " << t;
    ASSERT_EQ(command.right, right) << "t = " << t;
  }
}

TEST(ScriptedController, ScriptedControllerHoldsAStepExactlyFromItsTime) {
  ScriptedController controller(threeSteps());
  EXPECT_EQ(controller.update(at(0.999)).left, 0);
  EXPECT_EQ(controller.update(at(1.0)).left, 100);
  EXPECT_EQ(controller.update(at(2.4999)).left, 100);
  EXPECT_EQ(controller.update(at(2.5)).left, -200);
}

TEST(ScriptedController, ScriptedControllerSkipsStepsBetweenTwoTicks) {
  ScriptedController controller(threeSteps());
  EXPECT_EQ(controller.update(at(0.5)).left, 0);
  const MotorCommand late = controller.update(at(3.0));  // jumps past the 1.0 step
  EXPECT_EQ(late.left, -200);
  EXPECT_EQ(late.right, 200);
  EXPECT_EQ(controller.update(at(100.0)).right, 0);
}

TEST(ScriptedController, ScriptedControllerFollowsTimeBack) {
  ScriptedController controller(threeSteps());
  EXPECT_EQ(controller.update(at(5.0)).left, 0);
  EXPECT_EQ(controller.update(at(1.5)).left, 100);
  EXPECT_EQ(controller.update(at(0.0)).left, 0);
  EXPECT_EQ(controller.update(at(3.0)).left, -200);
}

TEST(ScriptedController, ScriptedControllerIsStoppedBeforeTheFirstStep) {
  ScriptedController controller(threeSteps());
  for (int k = 0; k < 100; ++k) {
    const MotorCommand command = controller.update(at(0.01 * k));
    ASSERT_EQ(command.left, 0) << "tick " << k;
    ASSERT_EQ(command.right, 0) << "tick " << k;
  }
  EXPECT_EQ(controller.update(at(1.0)).left, 100);
}

TEST(ScriptedController, ScriptedControllerWithNoStepsIsStopped) {
  ScriptedController controller(ScriptedParams{});
  const MotorCommand command = controller.update(at(10.0));
  EXPECT_EQ(command.left, 0);
  EXPECT_EQ(command.right, 0);
}

TEST(ScriptedController, ScriptedControllerSortsUnorderedSteps) {
  ScriptedParams params;
  params.steps = {{.t = 2.0, .left = 50, .right = 60},
                  {.t = 1.0, .left = 10, .right = 20},
                  {.t = 2.0, .left = 70, .right = 80}};  // same t as the first: listed last wins
  ScriptedController controller(params);
  EXPECT_EQ(controller.update(at(1.5)).left, 10);
  EXPECT_EQ(controller.update(at(2.5)).left, 70);
  EXPECT_EQ(controller.update(at(2.5)).right, 80);
}

}  // namespace
}  // namespace zt::ctl
