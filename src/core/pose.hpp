#pragma once
// Planar pose in the arena frame: origin at the screen's bottom-left corner, x along the long edge,
// y along the short edge, z up; yaw 0 faces +x, counter-clockwise positive.
#include <Eigen/Geometry>

namespace zt {

struct Pose2 {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad, counter-clockwise from +x
};

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Iso3 = Eigen::Isometry3d;

// Yaw (rotation about +z) of a 3-D orientation, in (-pi, pi].
double yawOf(const Quat& q);

}  // namespace zt
