#include "sensors/camera_factory.hpp"

#include <atomic>
#include <stdexcept>

namespace zt::sensors {
namespace {

// Set once at program start; atomic because the experiment runner builds worlds on many threads.
std::atomic<CameraFactory> g_rendered{nullptr};

}  // namespace

void setRenderedCameraFactory(CameraFactory factory) {
  g_rendered.store(factory);
}

std::unique_ptr<PixyCamera> makePixyCamera(const desc::WorldDescription& world) {
  if (world.camera.mode != desc::CameraMode::Rendered) return std::make_unique<GeometricPixy>(world);
  const CameraFactory rendered = g_rendered.load();
  if (!rendered)
    throw std::logic_error(
        "camera.mode rendered: this program did not install the rendered camera "
        "(sensors::installRenderedCamera)");
  return rendered(world);
}

}  // namespace zt::sensors
