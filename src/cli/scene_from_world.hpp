#pragma once
// The renderer's view of a live trial: every body's pose now (shared by `render` and
// `render-bench`).
#include "render/renderer.hpp"
#include "sim/world.hpp"

namespace zt::cli {

inline render::SceneState sceneOf(const sim::World& world) {
  render::SceneState s;
  for (int i = 0; i < world.robotCount(); ++i) s.robots.push_back(world.physics().robotPose(i));
  for (int i = 0; i < world.puckCount(); ++i) s.pucks.push_back(world.physics().puckPose(i));
  return s;
}

}  // namespace zt::cli
