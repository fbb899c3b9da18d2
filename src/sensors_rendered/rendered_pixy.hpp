#pragma once
// The rendered Pixy (camera.mode: rendered): robot i's view rendered off-screen with OSMesa at its
// pixy_optical frame through the world's lens (render::Renderer: URDF visuals, the TV showing the
// field image, room light, the own skirt in the lower image), then segmented exactly as the
// firmware does (vision::detectBlocks with the taught signatures of camera.signatures and the
// camera.ccc parameters). Range, transfer and latency are PixyFeed / receive(), as for the
// geometric camera.
//
// Nothing is re-rendered when nothing in view moved: a robot's frame is reused when its own pose
// is bit-identical to its last render's and every body whose pose changed was and is outside
// the lens's field angle (a bounding sphere test around the body).
#include <memory>
#include <vector>

#include "render/renderer.hpp"
#include "sensors/pixy.hpp"

namespace zt::sensors {

class RenderedPixy final : public PixyCamera {
 public:
  // world.camera.signature_set must hold the taught signatures (loaded by the world loader in
  // rendered mode).
  explicit RenderedPixy(const desc::WorldDescription& world);
  ~RenderedPixy() override;
  std::vector<vision::Block> frame(const WorldView& view, int robot) override;

  // Robot `robot`'s last rendered image (no label image: it would double the render cost).
  const ImageRgba8& lastImage(int robot) const;
  int renders() const;  // frames actually rendered (the rest were reused)
  int frames() const;   // frames asked for

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Makes sensors::makePixyCamera (sensors/camera_factory.hpp) build a RenderedPixy for
// camera.mode rendered. A program that runs rendered worlds calls it once at start.
void installRenderedCamera();

}  // namespace zt::sensors
