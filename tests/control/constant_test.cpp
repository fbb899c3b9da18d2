#include "control/constant.hpp"

#include <gtest/gtest.h>

namespace zt::ctl {
namespace {

TEST(ConstantController, ConstantControllerAlwaysReturnsItsCommand) {
  ConstantController controller(ConstantParams{.left = 200, .right = -150});
  for (int k = 0; k < 1000; ++k) {
    Readings readings;
    readings.time = 0.01 * k;
    readings.dt = 0.01;
    readings.encoder_left = static_cast<std::int16_t>(37 * k);
    readings.encoder_right = static_cast<std::int16_t>(-11 * k);
    readings.prox_left_leds = static_cast<std::uint8_t>(k % 7);
    readings.prox_right_leds = static_cast<std::uint8_t>((k / 7) % 7);
    const MotorCommand command = controller.update(readings);
    ASSERT_EQ(command.left, 200) << "tick " << k;
    ASSERT_EQ(command.right, -150) << "tick " << k;
  }
}

}  // namespace
}  // namespace zt::ctl
