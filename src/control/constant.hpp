#pragma once
// Calibration controller: the same motor command at every tick (straight runs, spins, arcs).
#include "controller.hpp"
#include "params.hpp"

namespace zt::ctl {

class ConstantController final : public Controller {
 public:
  explicit ConstantController(ConstantParams params);
  MotorCommand update(const Readings& readings) override;
  bool readsProximity() const override { return false; }
  bool readsCamera() const override { return false; }
  bool readsFieldSensors() const override { return false; }

 private:
  MotorCommand command_;
};

}  // namespace zt::ctl
