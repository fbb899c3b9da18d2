#include "sensors/proximity.hpp"

#include <cmath>
#include <limits>

namespace zt::sensors {
namespace {

constexpr std::array<double, 6> kBrightnessLevels{4, 15, 32, 55, 85, 120};

double nearestInCone(const phys::PhysicsWorld& world, int robot, const Iso3& sensor,
                     const std::array<double, 3>& angles, double side, double range) {
  double nearest = std::numeric_limits<double>::infinity();
  const Vec3 from = sensor.translation();
  for (double a : angles) {
    const Vec3 dir = sensor.linear() * Vec3(std::cos(a), side * std::sin(a), 0.0);
    // Counts change in ~5 cm steps of distance: the default ray cast (mm accurate) is enough.
    if (auto hit =
            world.rayCast(from, from + dir * range, robot, phys::PhysicsWorld::RayAccuracy::Fast)) {
      nearest = std::min(nearest, hit->distance);
    }
  }
  return nearest;
}

}  // namespace

std::uint8_t proximityCounts(double distance, double range) {
  std::uint8_t counts = 0;
  for (double level : kBrightnessLevels) {
    if (distance <= range * std::sqrt(level / kBrightnessLevels.back())) ++counts;
  }
  return counts;
}

ProximityReading readProximity(const phys::PhysicsWorld& world, int robot, const Iso3& robot_pose,
                               const Iso3& sensor_in_body, const ProximityDef& def) {
  const Iso3 sensor = robot_pose * sensor_in_body;
  ProximityReading r;
  r.left_leds = proximityCounts(nearestInCone(world, robot, sensor, def.ray_angles, +1, def.range),
                                def.range);
  r.right_leds = proximityCounts(nearestInCone(world, robot, sensor, def.ray_angles, -1, def.range),
                                 def.range);
  return r;
}

}  // namespace zt::sensors
