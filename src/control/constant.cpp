#include "constant.hpp"

namespace zt::ctl {

ConstantController::ConstantController(ConstantParams params)
    : command_{params.left, params.right} {}

MotorCommand ConstantController::update(const Readings& /*readings*/) {
  return command_;
}

}  // namespace zt::ctl
