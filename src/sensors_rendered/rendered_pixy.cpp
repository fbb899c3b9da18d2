#include "sensors_rendered/rendered_pixy.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sensors/camera_factory.hpp"
#include "sensors_rendered/render_scene.hpp"

namespace zt::sensors {
namespace {

bool samePose(const Iso3& a, const Iso3& b) {
  return a.matrix() == b.matrix();
}

// Radius of a sphere around the body-frame origin holding every visual vertex.
double visualRadius(const desc::BodyDescription& body) {
  double r = 0.0;
  for (const desc::Visual& v : body.visuals) {
    const auto& p = v.mesh.positions;
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      r = std::max(r, (v.pose * Vec3(p[k], p[k + 1], p[k + 2])).norm());
  }
  return r;
}

}  // namespace

struct RenderedPixy::Impl {
  const desc::WorldDescription& world;
  render::Renderer renderer;
  Lens lens;
  double robot_radius = 0.0;  // m
  double puck_radius = 0.0;   // m
  struct Last {
    bool valid = false;
    std::vector<Iso3> robots;
    std::vector<Iso3> pucks;
    std::vector<vision::Block> blocks;
    ImageRgba8 image;
  };
  std::map<int, Last> last;
  int renders = 0;
  int frames = 0;

  explicit Impl(const desc::WorldDescription& w)
      : world(w),
        renderer(w, render::cameraRenderOptions(w)),
        lens(w.camera.lens),
        robot_radius(visualRadius(w.robots.body)),
        puck_radius(visualRadius(w.pucks.body)) {}

  bool inView(const Iso3& cam_inv, const Iso3& body, double radius) const {
    const Vec3 c = cam_inv * body.translation();
    const double d = c.norm();
    if (d <= radius) return true;
    const double off_axis = std::acos(std::clamp(c.z() / d, -1.0, 1.0));
    return off_axis <= lens.maxFieldAngle() + std::asin(radius / d);
  }

  bool nothingInViewMoved(const Last& l, const render::SceneState& s, int robot,
                          const Iso3& cam_inv) const {
    if (!l.valid || !samePose(l.robots[static_cast<std::size_t>(robot)],
                              s.robots[static_cast<std::size_t>(robot)]))
      return false;
    const auto check = [&](const std::vector<Iso3>& was, const std::vector<Iso3>& now, double r) {
      for (std::size_t k = 0; k < now.size(); ++k) {
        if (samePose(was[k], now[k])) continue;
        if (inView(cam_inv, was[k], r) || inView(cam_inv, now[k], r)) return false;
      }
      return true;
    };
    return check(l.robots, s.robots, robot_radius) && check(l.pucks, s.pucks, puck_radius);
  }
};

RenderedPixy::RenderedPixy(const desc::WorldDescription& world)
    : impl_(std::make_unique<Impl>(world)) {}
RenderedPixy::~RenderedPixy() = default;

std::vector<vision::Block> RenderedPixy::frame(const WorldView& view, int robot) {
  Impl& m = *impl_;
  ++m.frames;
  render::SceneState s = sceneOf(view.physics);
  const Iso3 cam =
      render::pixyCameraPose(m.world.robots.body, s.robots[static_cast<std::size_t>(robot)]);
  Impl::Last& l = m.last[robot];
  if (m.nothingInViewMoved(l, s, robot, cam.inverse())) return l.blocks;
  ++m.renders;
  l.image = m.renderer.renderCamera(s, cam, m.world.camera.lens);
  l.blocks = vision::detectBlocks(l.image, m.world.camera.signature_set, m.world.camera.ccc);
  l.robots = std::move(s.robots);
  l.pucks = std::move(s.pucks);
  l.valid = true;
  return l.blocks;
}

const ImageRgba8& RenderedPixy::lastImage(int robot) const {
  return impl_->last.at(robot).image;
}
int RenderedPixy::renders() const {
  return impl_->renders;
}
int RenderedPixy::frames() const {
  return impl_->frames;
}

void installRenderedCamera() {
  setRenderedCameraFactory([](const desc::WorldDescription& world) -> std::unique_ptr<PixyCamera> {
    return std::make_unique<RenderedPixy>(world);
  });
}

}  // namespace zt::sensors
