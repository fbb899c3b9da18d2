#include "tools/kinematic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <memory>
#include <stdexcept>
#include <variant>

#include "control/oc2.hpp"
#include "core/arena_image.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/steps.hpp"
#include "sensors/encoders.hpp"
#include "sensors/phototransistor.hpp"
#include "sim/world.hpp"

namespace zt::tools {
namespace {

constexpr double kNearGoal = 0.15;    // m, "near the goal" distance, as the orbit tests use
constexpr int kFootprintPoints = 12;  // samples on the disc besides its centre

// The 2D simulator's sensors, robot frame (x ahead, y left), m; docs/peer-2d-simulator.md §7.1
constexpr double kSimAhead = 0.0726;
constexpr double kSimSide = 0.0514;

ctl::DriveCalibration driveOf(const desc::ControllerDef& def) {
  if (const auto* oc2 = std::get_if<ctl::Oc2Params>(&def)) return oc2->drive;
  return ctl::DriveCalibration{};
}

// The counts per metre of belt the controller assumes: the ideal encoders report exactly that.
double encoderCountsPerMetre(const desc::ControllerDef& def) {
  if (const auto* oc2 = std::get_if<ctl::Oc2Params>(&def)) return oc2->encoder_counts_per_metre;
  return ctl::Oc2Params{}.encoder_counts_per_metre;
}

// Points of a disc of radius r about the origin: the centre and a sunflower spiral (m).
std::vector<std::array<double, 2>> footprint(double r) {
  std::vector<std::array<double, 2>> pts{{0.0, 0.0}};
  if (!(r > 0.0)) return pts;
  for (int k = 0; k < kFootprintPoints; ++k) {
    const double rho = r * std::sqrt((k + 0.5) / kFootprintPoints);
    const double phi = 2.39996322972865332 * k;  // rad, the golden angle
    pts.push_back({rho * std::cos(phi), rho * std::sin(phi)});
  }
  return pts;
}

struct GoalGeometry {
  double cx = 0.0, cy = 0.0;                 // m, centroid of the goal pixels
  std::vector<std::array<double, 2>> cells;  // m, goal pixel centres (subsampled)
};

GoalGeometry goalOf(const desc::ArenaDef& arena) {
  const ImageRgba8& e = arena.eval_image;
  GoalGeometry g;
  int n = 0;
  const int stride = std::max(1, e.width / 240);  // about 4 mm cells: enough for a 0.15 m test
  for (int y = 0; y < e.height; ++y) {
    for (int x = 0; x < e.width; ++x) {
      if (e.at(x, y).r >= 128) continue;
      const ArenaPos p =
          pixelToArena(x + 0.5, y + 0.5, arena.width, arena.height, e.width, e.height);
      g.cx += p.x;
      g.cy += p.y;
      ++n;
      if (x % stride == 0 && y % stride == 0) g.cells.push_back({p.x, p.y});
    }
  }
  if (n == 0) throw InputError(arena.eval, "arena.eval", "at least one goal pixel (red < 128)");
  g.cx /= n;
  g.cy /= n;
  return g;
}

bool nearGoal(const GoalGeometry& g, double x, double y) {
  return std::any_of(g.cells.begin(), g.cells.end(), [&](const std::array<double, 2>& c) {
    return std::hypot(c[0] - x, c[1] - y) < kNearGoal;
  });
}

bool onBlack(const desc::ArenaDef& arena, double x, double y) {
  const ImageRgba8& f = arena.field_image;
  const PixelPos p = arenaToPixel(x, y, arena.width, arena.height, f.width, f.height);
  const int px = static_cast<int>(std::floor(p.x)), py = static_cast<int>(std::floor(p.y));
  if (!f.contains(px, py)) return false;
  const Rgba8 c = f.at(px, py);
  return c.r + c.g + c.b == 0;
}

// One field sample: the twin's reading chain for a uniform screen of the footprint's mean
// luminance (sensors/phototransistor.hpp), with the sensor's noise.
class FieldSampler {
 public:
  FieldSampler(const desc::WorldDescription& w, double footprint_radius, std::uint64_t seed)
      : def_(w.robots.phototransistors),
        screen_(w.arena),
        cal_(sensors::calibrationFor(screen_, def_)),
        disc_(footprint(footprint_radius)),
        cone_(M_PI * std::sin(def_.half_angle) * std::sin(def_.half_angle)),
        noise_(seed) {}

  float read(const Pose2& robot, double ahead, double left) {
    const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
    const double x = robot.x + c * ahead - s * left, y = robot.y + s * ahead + c * left;
    double lum = 0.0;
    for (const auto& d : disc_) lum += screen_.luminance(x + d[0], y + d[1]);
    lum /= static_cast<double>(disc_.size());
    const double t = sensors::dischargeTime(cone_ * lum, def_) + def_.noise * noise_.normal();
    const double clamped = std::clamp(t, 0.0, def_.timeout);
    return static_cast<float>(sensors::fieldValue(sensors::toMicros(clamped), cal_));
  }

 private:
  desc::PhototransistorDef def_;
  sensors::TvScreen screen_;
  sensors::LineCalibration cal_;
  std::vector<std::array<double, 2>> disc_;
  double cone_;
  Rng noise_;
};

// Sensor offsets in the robot frame (x ahead, y left), m, in PhototransistorDef order.
std::array<std::array<double, 2>, 4> robotSensorOffsets(const desc::WorldDescription& w) {
  std::array<std::array<double, 2>, 4> out{};
  const auto& names = w.robots.phototransistors.sensors;
  if (names.size() != 4) throw std::invalid_argument("kinematic: needs four phototransistors");
  for (std::size_t k = 0; k < 4; ++k) {
    const desc::Frame* f = w.robots.body.findFrame(names[k]);
    if (f == nullptr) throw std::invalid_argument("kinematic: no frame " + names[k]);
    out[k] = {f->pose.translation().x(), f->pose.translation().y()};
  }
  return out;
}

}  // namespace

KinematicResult runKinematic(const desc::WorldDescription& w, const Pose2& start, int start_index,
                             const KinematicOptions& o) {
  if (w.arena.field_image.width == 0 || w.arena.eval_image.width == 0)
    throw std::invalid_argument("kinematic: the world needs arena.field and arena.eval");
  const GoalGeometry goal = goalOf(w.arena);
  const std::uint64_t seed = deriveSeed(w.trial.seed, w.trial.index, start_index, "kinematic");
  FieldSampler sampler(w, o.footprint_radius, seed);
  auto controller = sim::makeController(w.robots.controller,
                                        deriveSeed(w.trial.seed, w.trial.index, start_index,
                                                   sim::controllerSeedStream(w.robots.controller)));
  const ctl::DriveCalibration drive = driveOf(w.robots.controller);
  const auto offsets = robotSensorOffsets(w);
  const double dt = 1.0 / w.robots.control_rate;
  const auto queue = static_cast<std::size_t>(std::max(0, w.robots.phototransistors.queue_length));
  const std::int64_t ticks = stepsIn(o.duration, w.robots.control_rate);
  const double lag = o.lag < 0.0 ? w.robots.motor.time_constant : o.lag;
  const double keep = lag > 0.0 ? 1.0 - std::exp(-dt / lag) : 1.0;  // per-tick lag step

  KinematicResult r;
  r.start = start;
  Pose2 p = start;
  double v = 0.0, omega = 0.0;
  // Ideal encoders: each track's belt travel, no slip (an unstuck robot's tracks never stall, so
  // a recovery that reads the encoders sees them turn).
  double belt_left = 0.0, belt_right = 0.0;  // m/s, each belt after the motor lag
  double counts_left = 0.0, counts_right = 0.0;  // counts
  const double counts_per_metre = encoderCountsPerMetre(w.robots.controller);
  std::deque<float> left_q, right_q;
  double cw = 0.0;
  long long scored = 0, black = 0, near = 0;
  for (long long k = 0; k < ticks; ++k) {
    ctl::Readings in;
    in.time = static_cast<double>(k) * dt;
    in.dt = dt;
    if (o.geometry == SensorGeometry::Robot) {
      const float l = sampler.read(p, offsets[0][0], offsets[0][1]);
      const float c1 = sampler.read(p, offsets[1][0], offsets[1][1]);
      const float c2 = sampler.read(p, offsets[2][0], offsets[2][1]);
      const float rr = sampler.read(p, offsets[3][0], offsets[3][1]);
      left_q.push_back(l);
      right_q.push_back(rr);
      while (left_q.size() > queue + 1) left_q.pop_front();
      while (right_q.size() > queue + 1) right_q.pop_front();
      in.left = left_q.front();  // queue_length ticks old (the oldest before the queue fills)
      in.right = right_q.front();
      in.centre = 0.5f * (c1 + c2);
      in.right_now = rr;
    } else {
      in.left = sampler.read(p, kSimSide, kSimSide);
      in.centre = sampler.read(p, kSimAhead, 0.0);
      in.right = sampler.read(p, kSimSide, -kSimSide);
      in.right_now = in.right;
    }
    in.encoder_left = sensors::encoderRegister(std::llround(counts_left));
    in.encoder_right = sensors::encoderRegister(std::llround(counts_right));
    const ctl::MotorCommand cmd = controller->update(in);
    const double bl = cmd.left / 400.0 * drive.full_speed,
                 br = cmd.right / 400.0 * drive.full_speed;
    v += keep * (0.5 * (bl + br) - v);
    omega += keep * ((br - bl) * drive.steering_efficiency / drive.gauge - omega);
    belt_left += keep * (bl - belt_left);
    belt_right += keep * (br - belt_right);
    counts_left += belt_left * dt * counts_per_metre;
    counts_right += belt_right * dt * counts_per_metre;

    Pose2 next = p;
    if (std::abs(omega) > 1e-9) {  // exact arc over the tick
      next.x += v / omega * (std::sin(p.yaw + omega * dt) - std::sin(p.yaw));
      next.y -= v / omega * (std::cos(p.yaw + omega * dt) - std::cos(p.yaw));
    } else {
      next.x += v * std::cos(p.yaw) * dt;
      next.y += v * std::sin(p.yaw) * dt;
    }
    next.yaw += omega * dt;
    next.x = std::clamp(next.x, o.wall_margin, w.arena.width - o.wall_margin);
    next.y = std::clamp(next.y, o.wall_margin, w.arena.height - o.wall_margin);
    if (in.time >= o.settle) {
      const double rx = p.x - goal.cx, ry = p.y - goal.cy, rad = std::hypot(rx, ry);
      const double vx = (next.x - p.x) / dt, vy = (next.y - p.y) / dt;
      if (rad > 0.0) cw += (vx * ry - vy * rx) / rad;  // > 0: clockwise seen from above
      black += onBlack(w.arena, p.x, p.y) ? 1 : 0;
      near += nearGoal(goal, p.x, p.y) ? 1 : 0;
      ++scored;
    }
    p = next;
  }
  r.end = p;
  if (scored > 0) {
    r.clockwise_speed = cw / static_cast<double>(scored);
    r.on_black = static_cast<double>(black) / static_cast<double>(scored);
    r.near_goal = static_cast<double>(near) / static_cast<double>(scored);
  }
  return r;
}

std::vector<Pose2> defaultKinematicStarts(const desc::WorldDescription& w) {
  const double W = w.arena.width, H = w.arena.height;
  return {{0.5 * W, 0.22 * H, 0.0},
          {0.12 * W, 0.22 * H, -1.0},
          {0.9 * W, 0.86 * H, 0.5},
          {0.5 * W, 0.81 * H, 3.1}};
}

}  // namespace zt::tools
