#pragma once
// The camera a world's camera.mode names. The geometric Pixy is built here; the rendered one lives
// in sensors_rendered/, which links OSMesa, so that nothing below the program that renders links
// the renderer: a program that runs rendered worlds installs it once at start
// (sensors::installRenderedCamera(), sensors_rendered/rendered_pixy.hpp), before any trial runs.
#include <memory>

#include "description/world_description.hpp"
#include "sensors/pixy.hpp"

namespace zt::sensors {

using CameraFactory = std::unique_ptr<PixyCamera> (*)(const desc::WorldDescription& world);

// The factory makePixyCamera calls for camera.mode rendered (nullptr: none installed).
void setRenderedCameraFactory(CameraFactory factory);

// GeometricPixy, or the installed rendered camera for camera.mode rendered; std::logic_error when
// the world asks for the rendered camera and the program installed none.
std::unique_ptr<PixyCamera> makePixyCamera(const desc::WorldDescription& world);

}  // namespace zt::sensors
