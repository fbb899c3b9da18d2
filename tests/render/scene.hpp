#pragma once
// Small scenes for the renderer tests: line.yaml's bodies, poses set by hand.
#include <cmath>

#include "description/world_loader.hpp"
#include "render/renderer.hpp"
#include "support/published_line.hpp"

namespace zt::render::test {

inline const desc::WorldDescription& lineWorld() {
  static const desc::WorldDescription w = zt::test::publishedLine({}, ZT_SOURCE_ROOT);
  return w;
}

inline Iso3 planar(double x, double y, double yaw = 0.0) {
  Iso3 p = Iso3::Identity();
  p.translate(Vec3(x, y, 0.0));
  p.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return p;
}

// Robot 0 in the middle of the screen facing +x (its left is +y).
inline Iso3 centreRobot() {
  const auto& w = lineWorld();
  return planar(w.arena.width / 2, w.arena.height / 2);
}

}  // namespace zt::render::test
