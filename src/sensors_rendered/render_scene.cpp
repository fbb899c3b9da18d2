#include "sensors_rendered/render_scene.hpp"

namespace zt::sensors {

render::SceneState sceneOf(const phys::PhysicsWorld& physics) {
  render::SceneState s;
  for (int i = 0; i < physics.robotCount(); ++i) s.robots.push_back(physics.robotPose(i));
  for (int i = 0; i < physics.puckCount(); ++i) s.pucks.push_back(physics.puckPose(i));
  return s;
}

}  // namespace zt::sensors
