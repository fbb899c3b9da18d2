#include "tools/camera_check.hpp"

#include <cmath>
#include <cstdio>

#include "core/steps.hpp"
#include "sensors/pixy.hpp"
#include "sensors_rendered/rendered_pixy.hpp"
#include "sim/world.hpp"
#include "vision/view_flags.hpp"

namespace zt::tools {
namespace {

constexpr const char* kFlagNames[3] = {"puck_left", "robot_left", "robot_right"};

bool flagOf(const vision::ViewFlags& f, int k) {
  return k == 0 ? f.puck_left : (k == 1 ? f.robot_left : f.robot_right);
}

// Blocks of the camera that set flag k (before the range limit and transfer, so that a block the
// other camera dropped for range is still found).
std::vector<vision::Block> causes(const std::vector<vision::Block>& all, int k,
                                  const desc::CameraDef& def) {
  std::vector<vision::Block> out;
  for (const auto& b : all) {
    const bool puck = b.signature == def.puck_signature;
    const bool robot = b.signature == def.robot_signature;
    if (k == 0 && puck && vision::isLeft(b, def.lens.width)) out.push_back(b);
    if (k == 1 && robot && vision::isLeft(b, def.lens.width)) out.push_back(b);
    if (k == 2 && robot && vision::isRight(b, def.lens.width)) out.push_back(b);
  }
  return out;
}

// Why the two cameras disagree on flag k, judged on the blocks that set it in the camera where
// it is set:
//   range limit  - such a block's estimated range is within 15 % of camera.*_range (the two
//                  cameras' blocks differ by a few pixels, which moves the estimate across it)
//   small block  - its area is under twice camera.ccc.min_block_area (the other camera's
//                  slightly different outline fell under the minimum)
//   centre line  - an edge lies within 3 px of the image centre (left/right test)
//   transfer     - the frame had more blocks than camera.max_blocks_sent (list order differs)
//   outline/occlusion - none of these: the footprints differ (occlusion by another robot,
//                  the lens or the rendered shading)
std::string reasonFor(const std::vector<vision::Block>& set_side,
                      const std::vector<vision::Block>& geo_all,
                      const std::vector<vision::Block>& ren_all, int k, const desc::CameraDef& def,
                      const sensors::PixyRange& range) {
  const auto sent = static_cast<std::size_t>(std::max(def.max_blocks_sent, 0));
  const std::vector<vision::Block> blocks = causes(set_side, k, def);
  for (const auto& b : blocks) {
    const double r = k == 0 ? range.puck(b) : range.robot(b);
    const double limit = k == 0 ? def.puck_range : def.robot_range;
    if (std::abs(r - limit) < 0.15 * limit) return "range limit";
  }
  for (const auto& b : blocks) {
    if ((b.width + 1) * (b.height + 1) < 2 * def.ccc.min_block_area) return "small block";
  }
  for (const auto& b : blocks) {
    const int left = b.x - b.width / 2;
    if (std::abs(left - def.lens.width / 2) <= 3 ||
        std::abs(left + b.width - def.lens.width / 2) <= 3)
      return "centre line";
  }
  if (geo_all.size() > sent || ren_all.size() > sent) return "transfer";
  return "outline/occlusion";
}

}  // namespace

CameraCheckResult runCameraCheck(const desc::WorldDescription& world, double duration) {
  desc::WorldDescription driving = world;
  driving.camera.mode = desc::CameraMode::Geometric;
  driving.trial.duration = duration;
  sim::World w(driving);
  sensors::GeometricPixy geo(driving);
  sensors::RenderedPixy ren(driving);
  const sensors::PixyRange range(driving);
  const desc::CameraDef& def = driving.camera;
  const std::int64_t steps_per_frame = stepsPerEvent(driving.physics.rate, def.frame_rate);
  CameraCheckResult r;
  for (std::int64_t s = 0; s < w.totalSteps(); ++s) {
    if (s % steps_per_frame == 0) {
      for (int i = 0; i < w.robotCount(); ++i) {
        const sensors::WorldView view{w.physics(), driving};
        const auto g = geo.frame(view, i);
        const auto q = ren.frame(view, i);
        const sensors::PixyFrame fg = sensors::receive(g, w.time(), def, range);
        const sensors::PixyFrame fr = sensors::receive(q, w.time(), def, range);
        ++r.frames;
        bool all = true;
        for (int k = 0; k < 3; ++k) {
          const bool a = flagOf(fg.flags, k), b = flagOf(fr.flags, k);
          r.set_geometric[static_cast<std::size_t>(k)] += a;
          r.set_rendered[static_cast<std::size_t>(k)] += b;
          if (a == b) {
            ++r.agreeing[static_cast<std::size_t>(k)];
            continue;
          }
          all = false;
          const std::string why = reasonFor(a ? fg.blocks : fr.blocks, g, q, k, def, range);
          r.disagreements.push_back({w.time(), i, kFlagNames[k], a, b, why});
          ++r.reasons[why];
        }
        r.agreeing_frames += all;
      }
    }
    w.step();
  }
  r.renders = ren.renders();
  return r;
}

void printCameraCheck(std::ostream& out, const CameraCheckResult& r, std::size_t max_listed) {
  char line[256];
  std::snprintf(line, sizeof line, "robot frames compared: %d (%d rendered, the rest reused)\n",
                r.frames, r.renders);
  out << line;
  std::snprintf(line, sizeof line, "all three flags agree: %d (%.1f %%)\n\n", r.agreeing_frames,
                100.0 * r.agreement());
  out << line << "| flag | agree | set (geometric) | set (rendered) |\n|---|---|---|---|\n";
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    std::snprintf(line, sizeof line, "| %s | %.1f %% | %d | %d |\n", kFlagNames[k],
                  r.frames ? 100.0 * r.agreeing[i] / r.frames : 100.0, r.set_geometric[i],
                  r.set_rendered[i]);
    out << line;
  }
  out << "\nwhy they disagree:\n";
  if (r.reasons.empty()) out << "  (never)\n";
  for (const auto& [why, n] : r.reasons) out << "  " << why << ": " << n << "\n";
  if (!r.disagreements.empty())
    out << "\nfirst disagreements (time s, robot, flag, geometric, rendered, reason):\n";
  for (std::size_t k = 0; k < r.disagreements.size() && k < max_listed; ++k) {
    const FlagDisagreement& d = r.disagreements[k];
    std::snprintf(line, sizeof line, "  %.2f  %d  %s  %d  %d  %s\n", d.time, d.robot,
                  d.flag.c_str(), d.geometric, d.rendered, d.reason.c_str());
    out << line;
  }
}

}  // namespace zt::tools
