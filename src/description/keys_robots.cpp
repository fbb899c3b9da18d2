// robots.*: how many, their URDF and skirt, placement, motors, tracks and phototransistors
// (robots.controller.* is keys_controller.cpp).
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

namespace {

// robots.count, body and placement, the control clock and the marker.
void addRobotPlacementKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey("robots.count", "-", "Number of Zumo 32U4 robots in the arena",
                        ZT_FIELD(robots.count), atLeast(0)));
  t.push_back(
      pathKey("robots.urdf",
              "URDF of one Zumo 32U4 robot (tracks, skirt, Pixy camera, marker and sensor frames), "
              "shared by every robot",
              ZT_FIELD(robots.urdf)));
  t.push_back(
      skirtPathKey("robots.skirt",
                   "SKIRT.yaml (zumotwin skirt) whose skirt replaces the robot URDF's skirt link "
                   "(collision and visuals; mass properties stay the URDF's) and whose friction "
                   "replaces physics.skirt_friction and physics.skirt_skirt_friction; \"\" = the "
                   "URDF's own skirt",
                   ZT_FIELD(robots.skirt)));
  t.push_back(posesKey(
      "robots.poses",
      "Start pose [x, y, yaw] of each robot in the arena frame, one per robot; an empty list "
      "places them at random without overlap, from trial.seed",
      ZT_FIELD(robots.poses), false));
  t.push_back(numberKey(
      "robots.min_wall_distance", "m",
      "Random placement keeps each robot's footprint at least this far from the arena edge",
      ZT_FIELD(robots.min_wall_distance), atLeast(0)));
  t.push_back(numberKey(
      "robots.control_rate", "Hz",
      "Controller ticks per second (the Pixy camera's frame rate); physics.rate must be a whole "
      "multiple of it",
      ZT_FIELD(robots.control_rate), above(0)));
  t.push_back(numberKey("robots.marker.radius", "m",
                        "Radius of the colour marker (the collar the other robots' Pixys see), "
                        "replacing the robot URDF's `marker` cylinder",
                        ZT_FIELD(robots.marker.radius), openClosed(0, 0.069)));
  t.push_back(numberKey("robots.marker.length", "m", "Height of the marker cylinder, bottom to top",
                        ZT_FIELD(robots.marker.length), openClosed(0, 0.1)));
  t.push_back(numberKey("robots.marker.height", "m",
                        "Height of the marker's centre above the screen",
                        ZT_FIELD(robots.marker.height), openClosed(0, 0.2)));
  addControllerKeys(t);
}

// robots.motor.* and robots.drive.*: gearmotors and tracks.
void addRobotDriveKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey(
      "robots.motor.gear_ratio", "-",
      "Nominal gearbox ratio (:1) of the Pololu HP micro metal gearmotors: 50, 75 or 100; sets "
      "free_speed and stall_force when those are 0",
      ZT_FIELD(robots.motor.gear_ratio), oneOf({50, 75, 100})));
  t.push_back(numberKey(
      "robots.motor.free_speed", "m/s",
      "Track belt speed at full duty with no load; 0 = derived from robots.motor.gear_ratio",
      ZT_FIELD(robots.motor.free_speed), atLeast(0)));
  t.push_back(numberKey("robots.motor.stall_force", "N",
                        "Force per track at full duty with the motor stalled; 0 = derived from "
                        "robots.motor.gear_ratio",
                        ZT_FIELD(robots.motor.stall_force), atLeast(0)));
  t.push_back(numberKey("robots.motor.time_constant", "s",
                        "First-order lag of the belt speed after a step in duty, without load",
                        ZT_FIELD(robots.motor.time_constant), above(0)));
  t.push_back(numberKey("robots.drive.track_friction", "-",
                        "Coulomb friction coefficient of the silicone tracks on the screen film",
                        ZT_FIELD(robots.drive.track_friction), atLeast(0)));
  t.push_back(numberKey(
      "robots.drive.steering_efficiency", "-",
      "Share (0..1] of the left/right track speed difference that becomes yaw rate; the rest "
      "is lost to track slip",
      ZT_FIELD(robots.drive.steering_efficiency), openClosed(0, 1)));
  t.push_back(
      numberKey("robots.drive.sprocket_radius", "m",
                "Effective drive sprocket radius that converts belt speed into encoder counts",
                ZT_FIELD(robots.drive.sprocket_radius), above(0)));
}

// robots.phototransistors.*: the four light sensors under the robot.
void addPhototransistorKeys(std::vector<KeySpec>& t) {
  t.push_back(namesKey(
      "robots.phototransistors.sensors",
      "Robot URDF frames (z toward the screen) of the four phototransistors, left to right: L "
      "(outer left), the two middle ones averaged into C, R (outer right)",
      ZT_FIELD(robots.phototransistors.sensors), 4));
  t.push_back(numberKey("robots.phototransistors.half_angle", "rad",
                        "Acceptance half-angle of each phototransistor's cone of view",
                        ZT_FIELD(robots.phototransistors.half_angle),
                        Range{0, 1.5707963267948966, true, true, {}}));
  t.push_back(
      numberKey("robots.phototransistors.rays", "-",
                "Cosine-weighted directions (a fixed spiral pattern) sampled in each sensor's cone",
                ZT_FIELD(robots.phototransistors.rays), closed(1, 1024)));
  t.push_back(numberKey("robots.phototransistors.responsivity", "A/lx",
                        "Photocurrent per lux of illuminance on the phototransistor",
                        ZT_FIELD(robots.phototransistors.responsivity), above(0)));
  t.push_back(numberKey("robots.phototransistors.capacitance", "F",
                        "Capacitor the photocurrent discharges in the RC read",
                        ZT_FIELD(robots.phototransistors.capacitance), above(0)));
  t.push_back(numberKey("robots.phototransistors.voltage_swing", "V",
                        "Voltage the capacitor discharges before the pin reads low (V_dd - V_IL)",
                        ZT_FIELD(robots.phototransistors.voltage_swing), above(0)));
  t.push_back(numberKey(
      "robots.phototransistors.timeout", "s",
      "Read timeout: a darker sensor reports this (Zumo32U4LineSensors: 2000 us); at most "
      "0.065535 s (a uint16 in us)",
      ZT_FIELD(robots.phototransistors.timeout), openClosed(0, 0.065535)));
  t.push_back(numberKey(
      "robots.phototransistors.noise", "s",
      "Standard deviation of the Gaussian noise on each read time, seeded per robot and sensor",
      ZT_FIELD(robots.phototransistors.noise), atLeast(0)));
  t.push_back(numberKey(
      "robots.phototransistors.queue_length", "ticks",
      "Control ticks by which L and R lag (a fixed-length queue standing in for sensors further "
      "back); 0 = no delay",
      ZT_FIELD(robots.phototransistors.queue_length), closed(0, 10000)));
}

}  // namespace

void addRobotKeys(std::vector<KeySpec>& t) {
  addRobotPlacementKeys(t);
  addRobotDriveKeys(t);
  addPhototransistorKeys(t);
}

}  // namespace zt::desc::detail
