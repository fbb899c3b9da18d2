#pragma once
// The renderer's view of the physics now: every robot's and puck's pose, in index order, for
// render::Renderer (the TV shows the description's field unless the caller sets SceneState::field).
// The one conversion from a live world to a render scene: the rendered Pixy, the render command
// and the instruments that render a trial all take their scenes from here.
#include "physics/physics_world.hpp"
#include "render/renderer.hpp"

namespace zt::sensors {

render::SceneState sceneOf(const phys::PhysicsWorld& physics);

}  // namespace zt::sensors
