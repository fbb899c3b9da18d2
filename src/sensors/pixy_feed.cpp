// What a robot keeps of its Pixy's frames: the range it estimates from a block's image position,
// the I2C transfer limit and the frame clock with its latency (pixy.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensors/pixy.hpp"

namespace zt::sensors {
namespace {

constexpr double kTimeEps = 1e-9;  // s, frame times are sums of periods; ticks are exact multiples

}  // namespace

PixyRange::PixyRange(const desc::WorldDescription& world) : lens_(world.camera.lens) {
  const desc::Frame* cam = world.robots.body.findFrame("pixy_optical");
  const desc::Frame* marker = world.robots.body.findFrame("marker");
  if (cam == nullptr || marker == nullptr)
    throw std::invalid_argument("PixyRange: robot URDF lacks pixy_optical or marker");
  camera_in_body_ = cam->pose;
  marker_height_ = marker->pose.translation().z();
}

double PixyRange::rangeAt(double px, double py, double height) const {
  const Vec3 d = camera_in_body_.linear() * lens_.unproject(px, py);
  const Vec3 o = camera_in_body_.translation();
  if (!(d.z() < 0.0) || o.z() <= height) return std::numeric_limits<double>::infinity();
  const double t = (height - o.z()) / d.z();
  const Vec3 p = o + t * d;
  return std::hypot(p.x(), p.y());
}

// Block fields are the firmware's inclusive-edge ones: left = x - width / 2 (integer division, as
// x = left + width / 2), right = left + width, top and bottom likewise.
double PixyRange::puck(const vision::Block& b) const {
  const int left = b.x - b.width / 2;
  const int top = b.y - b.height / 2;
  return rangeAt(left + 0.5 * (b.width + 1), top + b.height + 0.5, 0.0);
}

double PixyRange::robot(const vision::Block& b) const {
  const int left = b.x - b.width / 2;
  const int top = b.y - b.height / 2;
  return rangeAt(left + 0.5 * (b.width + 1), top + 0.5 * (b.height + 1), marker_height_);
}

PixyFrame receive(const std::vector<vision::Block>& all, double capture_time,
                  const desc::CameraDef& def, const PixyRange& range) {
  PixyFrame f;
  f.capture_time = capture_time;
  const std::size_t sent =
      std::min(all.size(), static_cast<std::size_t>(std::max(def.max_blocks_sent, 0)));
  for (std::size_t k = 0; k < sent; ++k) {
    const vision::Block& b = all[k];
    if (b.signature == def.puck_signature && range.puck(b) > def.puck_range) continue;
    if (b.signature == def.robot_signature && range.robot(b) > def.robot_range) continue;
    f.blocks.push_back(b);
  }
  f.flags = vision::sideFlags(f.blocks, def.puck_signature, def.robot_signature, def.lens.width);
  return f;
}

PixyFeed::PixyFeed(const desc::CameraDef& def)
    : period_(1.0 / def.frame_rate), latency_(def.latency) {}

bool PixyFeed::frameDue(double t) const {
  return t + kTimeEps >= static_cast<double>(frames_) * period_;
}

void PixyFeed::push(PixyFrame frame) {
  while (static_cast<double>(frames_) * period_ <= frame.capture_time + kTimeEps) ++frames_;
  queue_.push_back(std::move(frame));
}

const PixyFrame& PixyFeed::current(double t) {
  const double seen_before = t - latency_ + kTimeEps;
  // Drop frames a newer deliverable frame has replaced.
  while (queue_.size() >= 2 && queue_[1].capture_time <= seen_before) queue_.pop_front();
  if (queue_.empty() || queue_.front().capture_time > seen_before) return none_;
  return queue_.front();
}

}  // namespace zt::sensors
