#include "tools/teach.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"
#include "vision/signature.hpp"

namespace zt::tools {
namespace {

Iso3 planarPose(double x, double y, double yaw) {
  Iso3 p = Iso3::Identity();
  p.translate(Vec3(x, y, 0.0));
  p.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return p;
}

TeachSample teachOne(render::Renderer& renderer, const desc::WorldDescription& world,
                     const render::SceneState& scene, std::uint32_t label, int signature,
                     const TeachOptions& o) {
  TeachSample t;
  t.signature = signature;
  const Iso3 camera = render::pixyCameraPose(world.robots.body, scene.robots.front());
  t.frame = renderer.renderCamera(scene, camera, o.lens, &t.labels);
  const vision::Rect box = boundingRect(t.labels, label);
  if (box.width < 2 || box.height < 2)
    throw std::runtime_error("teach: signature " + std::to_string(signature) +
                             ": the object is not in robot 0's view");
  t.region = {box.x + box.width / 4, box.y + box.height / 4, std::max(1, box.width / 2),
              std::max(1, box.height / 2)};
  int on_object = 0;
  for (int y = t.region.y; y < t.region.y + t.region.height; ++y)
    for (int x = t.region.x; x < t.region.x + t.region.width; ++x)
      on_object += t.labels.at(x, y) == label;
  if (on_object < 0.9 * t.region.width * t.region.height)
    throw std::runtime_error("teach: signature " + std::to_string(signature) +
                             ": the object fills less than 90 % of its teaching rectangle");
  return t;
}

// Gaussian per-channel noise, rounded and clamped to 0..255 (alpha untouched).
void addPixelNoise(ImageRgba8& img, double sigma, Rng& rng) {
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double v = img.rgba[i] + sigma * rng.normal();
    img.rgba[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
}

}  // namespace

vision::Rect boundingRect(const render::LabelImage& labels, std::uint32_t id) {
  int x0 = labels.width, y0 = labels.height, x1 = -1, y1 = -1;
  for (int y = 0; y < labels.height; ++y)
    for (int x = 0; x < labels.width; ++x)
      if (labels.at(x, y) == id) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
      }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

TeachResult teachSignatures(const desc::WorldDescription& world, const TeachOptions& o) {
  render::Renderer renderer(world, o.render);
  const double cx = world.arena.width / 2, cy = world.arena.height / 2;
  TeachResult r;

  render::SceneState puck_scene;
  puck_scene.robots = {planarPose(cx, cy, 0.0)};
  puck_scene.pucks = {planarPose(cx + o.puck_distance, cy, 0.0)};
  r.samples.push_back(teachOne(renderer, world, puck_scene, render::kLabelPuck, kPuckSignature, o));

  render::SceneState robot_scene;
  robot_scene.robots = {planarPose(cx, cy, 0.0), planarPose(cx + o.robot_distance, cy, M_PI)};
  r.samples.push_back(
      teachOne(renderer, world, robot_scene, render::kLabelMarker + 1, kRobotSignature, o));

  Rng rng(deriveSeed(world.trial.seed, world.trial.index, 0, "pixy_teach"));
  for (TeachSample& s : r.samples) addPixelNoise(s.frame, o.noise, rng);
  for (const TeachSample& s : r.samples)
    r.signatures.push_back(vision::teachSignature(s.frame, s.region, s.signature, o.params));
  return r;
}

}  // namespace zt::tools
