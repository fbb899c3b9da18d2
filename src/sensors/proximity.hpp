#pragma once
// The Zumo 32U4's front proximity sensors (two IR LEDs, one TSSP77038 receiver at the front):
// countsFrontWithLeftLeds() / countsFrontWithRightLeds() report how many of the six brightness
// levels {4, 15, 32, 55, 85, 120} (Pololu library defaults) gave a reflection. Reflected intensity
// falls as 1/d^2, so level k detects an object up to d_k = range * sqrt(level_k / 120).
// Each LED lights a cone to its side of the heading; the cone is sampled with rays at the sensor's
// height, which is above the pucks: walls and robots are seen, pucks are not (as on the robot,
// where pucks are too low for the front sensor).
#include <array>
#include <cstdint>

#include "core/pose.hpp"
#include "physics/physics_world.hpp"

namespace zt::sensors {

struct ProximityDef {
  double range = 0.30;  // m, detection distance at the brightest level (EST, Pololu:
                        // "up to about 30 cm" for a reflective object)
  std::array<double, 3> ray_angles{0.09, 0.35, 0.61};  // rad, left cone; mirrored for the right
};

struct ProximityReading {
  std::uint8_t left_leds = 0;   // 0..6
  std::uint8_t right_leds = 0;  // 0..6
};

// Counts for an object at distance d (m); exposed for tests.
std::uint8_t proximityCounts(double distance, double range);

// sensor_in_body: the URDF's proximity_front frame in the robot body frame.
ProximityReading readProximity(const phys::PhysicsWorld& world, int robot, const Iso3& robot_pose,
                               const Iso3& sensor_in_body, const ProximityDef& def);

}  // namespace zt::sensors
