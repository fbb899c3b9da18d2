#include "tools/skirt_bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "control/params.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/steps.hpp"
#include "description/image_file.hpp"
#include "description/world_loader.hpp"
#include "experiment/files.hpp"
#include "render/renderer.hpp"
#include "sensors_rendered/render_scene.hpp"
#include "sim/world.hpp"
#include "skirt/skirt.hpp"

namespace zt::tools {
namespace {

namespace fs = std::filesystem;
using Vec2 = Eigen::Vector2d;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSpinUp = 0.1;  // s, motor lag (time constant 0.05 s) lost at the start

double beltSpeed(int command) {
  return kFullSpeed * command / 400.0;
}

// Half the larger footprint side of a puck (boxes: the Lego parts).
double puckHalfSize(const desc::BodyDescription& puck) {
  double half = 0.0;
  for (const desc::CollisionShape& s : puck.shapes) {
    if (s.kind == desc::ShapeKind::Box)
      half = std::max({half, 0.5 * s.box_size.x(), 0.5 * s.box_size.y()});
    if (s.kind == desc::ShapeKind::Cylinder || s.kind == desc::ShapeKind::Sphere)
      half = std::max(half, s.radius);
    for (const Vec3& p : s.hull_points) half = std::max(half, (s.pose * p).head<2>().norm());
  }
  return half;
}

double frontReach(const skirt::SkirtGeometry& g) {
  double x = 0.0;
  for (const Vec2& p : g.outline.points) x = std::max(x, p.x());
  return x;
}

struct Approach {
  Pose2 start;
  double angle = 0.0;
  double offset = 0.0;
  int speed = 0;
  int turn_dir = 1;  // +1 counter-clockwise (toward a target on the left)
};

// Robot `robot`'s nominal start rotated about the target and shifted sideways, and its speed.
Approach randomApproach(const Pose2& nominal, const Vec2& target, const SkirtScenario& sc,
                        std::uint64_t seed, std::uint64_t trial, int robot) {
  Rng rng(deriveSeed(seed, trial, robot, "approach"));
  Approach a;
  a.angle = rng.uniform(-sc.angle_spread, sc.angle_spread);
  a.offset = rng.uniform(-sc.offset_spread, sc.offset_spread);
  a.speed = sc.speed_min +
            static_cast<int>(std::floor(rng.uniform() * (sc.speed_max - sc.speed_min + 1)));
  const bool tie_left = rng.uniform() < 0.5;
  const double distance = (target - Vec2(nominal.x, nominal.y)).norm();
  const double yaw = nominal.yaw + a.angle;
  const Vec2 h(std::cos(yaw), std::sin(yaw)), l(-std::sin(yaw), std::cos(yaw));
  const Vec2 p = target - distance * h + a.offset * l;
  a.start = Pose2{p.x(), p.y(), yaw};
  // The target lies at lateral -offset in the robot frame: turn toward it.
  a.turn_dir = std::abs(a.offset) < 1e-3 ? (tie_left ? 1 : -1) : (a.offset < 0 ? 1 : -1);
  return a;
}

std::int16_t cmd(double v) {
  return static_cast<std::int16_t>(std::lround(v));
}

struct Script {
  ctl::ScriptedParams params;
  double end = 0.0;  // s, motors off from here
};

Script manoeuvre(const Approach& a, double t_in, double t_turn, double back_out) {
  Script s;
  auto& st = s.params.steps;
  st.push_back({0.0, cmd(a.speed), cmd(a.speed)});
  double t = t_in;
  if (t_turn > 0.0) {
    st.push_back({t, cmd(-a.turn_dir * kTurnSpeed), cmd(a.turn_dir * kTurnSpeed)});
    t += t_turn;
  }
  st.push_back({t, cmd(-a.speed), cmd(-a.speed)});
  t += back_out;
  st.push_back({t, 0, 0});
  s.end = t;
  return s;
}

// The world with each driving robot at its approach start running its manoeuvre script, the
// others standing still, and the trial long enough to settle after the last command.
desc::WorldDescription scriptedWorld(const desc::WorldDescription& base,
                                     const std::vector<Approach>& approach, double t_in,
                                     double t_turn, double back_out) {
  desc::WorldDescription w = base;
  w.robots.controller_per_robot.clear();
  double end = 0.0;
  for (int i = 0; i < w.robots.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (k < approach.size()) {
      const Script s = manoeuvre(approach[k], t_in, t_turn, back_out);
      w.robots.poses[k] = approach[k].start;
      w.robots.controller_per_robot.emplace_back(s.params);
      end = std::max(end, s.end);
    } else {
      w.robots.controller_per_robot.emplace_back(ctl::ConstantParams{});  // stands still
    }
  }
  w.trial.duration = end + kSettleTime;
  return w;
}

// Mean lateral position (m, + left) of the pucks in robot i's frame.
double pucksLateral(const sim::World& sw, int i) {
  const Pose2 r = sw.robot(i).pose;
  double sum = 0.0;
  for (int k = 0; k < sw.puckCount(); ++k) {
    const Vec3 p = sw.puckPosition(k);
    sum += -std::sin(r.yaw) * (p.x() - r.x) + std::cos(r.yaw) * (p.y() - r.y);
  }
  return sw.puckCount() > 0 ? sum / sw.puckCount() : 0.0;
}

Vec2 targetOf(const desc::WorldDescription& w, const SkirtScenario& sc) {
  if (sc.both_drive) {
    const Pose2 &a = w.robots.poses.at(0), &b = w.robots.poses.at(1);
    return Vec2(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
  }
  Vec2 c = Vec2::Zero();
  for (const Pose2& p : w.pucks.poses) c += Vec2(p.x, p.y);
  return c / static_cast<double>(w.pucks.poses.size());
}

// A robot that has not moved since `since` while commanded.
struct StuckWatch {
  Pose2 ref;
  double since = 0.0;
  bool stuck = false;
  void update(const sim::RobotSnapshot& r, double t) {
    const bool commanded = r.command.left != 0 || r.command.right != 0;
    const double moved = std::hypot(r.pose.x - ref.x, r.pose.y - ref.y);
    const double turned = std::abs(std::remainder(r.pose.yaw - ref.yaw, 2.0 * std::numbers::pi));
    if (!commanded || moved > kStuckDistance || turned > kStuckTurn) {
      ref = r.pose;
      since = t;
    } else if (t - since >= kStuckWindow) {
      stuck = true;
    }
  }
};

struct EndState {
  int escaped = 0;
  double wall = std::numeric_limits<double>::infinity();  // m, nearest puck centre to a wall
  int extracted = 0;
  int lost = 0;
  bool all_free = true;
};

// under_ever[k] becomes true once puck k's centre is inside a skirt outline.
EndState judge(const sim::World& sw, const skirt::Outline& outline, double half,
               std::vector<bool>* under_ever) {
  const desc::WorldDescription& w = sw.description();
  EndState e;
  for (int k = 0; k < sw.puckCount(); ++k) {
    if (sw.health().escaped_pucks.count(k)) {
      ++e.escaped;  // left the screen (over or through a wall): neither extracted nor lost
      e.all_free = false;
      continue;
    }
    const Vec3 p = sw.puckPosition(k);
    const double wall = std::min({p.x(), w.arena.width - p.x(), p.y(), w.arena.height - p.y()});
    e.wall = std::min(e.wall, wall);
    bool under = false;
    double clear = std::numeric_limits<double>::infinity();
    for (int i = 0; i < sw.robotCount(); ++i) {
      const Pose2 r = sw.robot(i).pose;
      const double c = std::cos(r.yaw), s = std::sin(r.yaw);
      const Vec2 d(p.x() - r.x, p.y() - r.y);
      const Vec2 local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      const double dist = skirt::signedDistance(outline, local);
      under = under || dist < 0.0;
      clear = std::min(clear, dist);
    }
    e.lost += under ? 1 : 0;
    if (under) (*under_ever)[static_cast<std::size_t>(k)] = true;
    e.extracted += (!under && wall >= kExtractWallDistance) ? 1 : 0;
    e.all_free = e.all_free && !under && clear >= half + kFreeGap;
  }
  return e;
}

bool holds(SkirtCriterion c, const EndState& e, int pucks) {
  switch (c) {
    case SkirtCriterion::Extract:
      return e.extracted == pucks && e.lost == 0;
    case SkirtCriterion::Free:
      return e.all_free;
    case SkirtCriterion::NotLost:
      return e.lost == 0 && e.escaped == 0;
    case SkirtCriterion::NoLock:
      return true;  // judged by the stuck watch
  }
  return false;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

const char* criterionText(SkirtCriterion c) {
  switch (c) {
    case SkirtCriterion::Extract:
      return "every puck's centre ends >= 0.03 m from every wall, none under a skirt or off the "
             "screen";
    case SkirtCriterion::Free:
      return "every puck ends >= 0.01 m clear of both skirts, none under a skirt or off the screen";
    case SkirtCriterion::NotLost:
      return "the puck's centre is never inside the skirt outline (control ticks) and it stays on "
             "the screen";
    case SkirtCriterion::NoLock:
      return "neither robot is stuck (< 5 mm and < 0.05 rad in 1 s while commanded)";
  }
  return "";
}

const std::vector<SkirtScenario>& skirtScenarios() {
  static const std::vector<SkirtScenario> table = [] {
    std::vector<SkirtScenario> t;
    SkirtScenario wall{"wall", SkirtCriterion::Extract, "a puck flush against a straight wall"};
    wall.angle_spread = 30 * kDeg;
    wall.offset_spread = 0.03;
    wall.turn_angle = 90 * kDeg;
    t.push_back(wall);
    SkirtScenario corner{"corner", SkirtCriterion::Extract,
                         "a puck in a corner, flush with both walls"};
    corner.angle_spread = 30 * kDeg;  // 15-75 deg off a wall; wider puts the robot off the screen
    corner.offset_spread = 0.02;
    corner.turn_angle = 90 * kDeg;
    t.push_back(corner);
    SkirtScenario two{"corner_two", SkirtCriterion::Extract,
                      "two pucks side by side along one wall, the first in the corner"};
    two.angle_spread = 30 * kDeg;
    two.offset_spread = 0.02;
    two.turn_angle = 90 * kDeg;
    t.push_back(two);
    SkirtScenario pinned{"pinned", SkirtCriterion::Free,
                         "a puck pinned between the robot and the flank of a robot standing still"};
    pinned.angle_spread = 30 * kDeg;
    pinned.offset_spread = 0.03;
    pinned.other_idle = true;
    pinned.turn_angle = 90 * kDeg;
    t.push_back(pinned);
    SkirtScenario clearance{"clearance", SkirtCriterion::NotLost,
                            "a 4x4 Lego plate (3.2 mm thick) in the open, pushed 0.2 m"};
    clearance.angle_spread = 30 * kDeg;
    clearance.offset_spread = 0.03;
    clearance.speed_min = 150;
    clearance.speed_max = 350;
    clearance.push_time = 0.0;
    clearance.push_distance = 0.2;
    t.push_back(clearance);
    SkirtScenario wedge{"wedge", SkirtCriterion::NoLock,
                        "two robots driving wedge to wedge, pushing on 1.5 s after contact"};
    wedge.angle_spread = 20 * kDeg;
    wedge.offset_spread = 0.03;
    wedge.both_drive = true;
    wedge.push_time = 1.5;
    t.push_back(wedge);
    return t;
  }();
  return table;
}

SkirtTrialSetup skirtTrialWorld(const desc::WorldDescription& world, const SkirtScenario& sc,
                                int trial) {
  desc::WorldDescription w = world;
  w.trial.index = static_cast<std::uint64_t>(trial);
  w.trial.record_rate = 0.0;
  const skirt::SkirtGeometry g = skirt::buildSkirt(w.robots.skirt_def);
  const double reach = frontReach(g);
  const double half = puckHalfSize(w.pucks.body);
  const Vec2 target = targetOf(w, sc);
  const auto seed = w.trial.seed;
  const auto index = w.trial.index;

  std::vector<Approach> approach{randomApproach(w.robots.poses.at(0), target, sc, seed, index, 0)};
  if (sc.both_drive)
    approach.push_back(randomApproach(w.robots.poses.at(1), target, sc, seed, index, 1));
  double t_contact = 0.0;
  const Approach& a0 = approach[0];
  if (sc.both_drive) {
    const Vec2 p0(approach[0].start.x, approach[0].start.y),
        p1(approach[1].start.x, approach[1].start.y);
    t_contact = std::max(0.0, (p1 - p0).norm() - 2.0 * reach) /
                (beltSpeed(approach[0].speed) + beltSpeed(approach[1].speed));
  } else {
    const double d = (target - Vec2(a0.start.x, a0.start.y)).norm();
    t_contact = std::max(0.0, d - reach - half) / beltSpeed(a0.speed);
  }
  const double t_in = t_contact + kSpinUp + sc.push_time + sc.push_distance / beltSpeed(a0.speed);
  const ctl::DriveCalibration cal;
  const double omega = 2.0 * beltSpeed(kTurnSpeed) * w.robots.drive.steering_efficiency / cal.gauge;
  const double t_turn = sc.turn_angle / omega;

  // The robot turns toward the side the pucks lie on once it has driven in (a robot would see it
  // with its camera): a first run up to the turn finds that side, then the trial runs from scratch
  // with the full script (both runs are identical up to the turn).
  if (sc.turn_angle > 0.0) {
    desc::WorldDescription probe = scriptedWorld(w, approach, t_in, t_turn, sc.back_out);
    probe.trial.duration = t_in;
    sim::World pw(probe);
    while (pw.stepCount() < pw.totalSteps() && !pw.failed()) pw.step();
    const double side = pucksLateral(pw, 0);
    if (std::abs(side) > 1e-3) approach[0].turn_dir = side > 0 ? 1 : -1;
  }
  return {scriptedWorld(w, approach, t_in, t_turn, sc.back_out), a0.angle, a0.offset, a0.speed};
}

SkirtTrialResult runSkirtTrial(const desc::WorldDescription& world, const SkirtScenario& sc,
                               int trial) {
  const SkirtTrialSetup setup = skirtTrialWorld(world, sc, trial);
  const desc::WorldDescription& w = setup.world;
  const skirt::SkirtGeometry g = skirt::buildSkirt(w.robots.skirt_def);
  const double half = puckHalfSize(w.pucks.body);

  SkirtTrialResult r;
  r.scenario = sc.name;
  r.skirt = w.robots.skirt_def.name;
  r.trial = trial;
  r.pucks = w.pucks.count;
  r.approach_angle = setup.approach_angle;
  r.approach_offset = setup.approach_offset;
  r.approach_speed = setup.approach_speed;

  sim::World sw(w);
  const std::int64_t per_tick = stepsPerEvent(w.physics.rate, w.robots.control_rate);
  std::vector<StuckWatch> watch(static_cast<std::size_t>(sw.robotCount()));
  for (int i = 0; i < sw.robotCount(); ++i)
    watch[static_cast<std::size_t>(i)].ref = sw.robot(i).pose;
  double last_bad = 0.0;
  std::vector<bool> under_ever(static_cast<std::size_t>(sw.puckCount()), false);
  EndState e;
  const std::int64_t total = sw.totalSteps();
  for (std::int64_t s = 0; s < total && !sw.failed(); ++s) {
    sw.step();
    if (sw.stepCount() % per_tick != 0 && sw.stepCount() != total) continue;
    const double t = sw.time();
    for (int i = 0; i < sw.robotCount(); ++i)
      watch[static_cast<std::size_t>(i)].update(sw.robot(i), t);
    e = judge(sw, g.outline, half, &under_ever);
    if (!holds(sc.criterion, e, r.pucks)) last_bad = t;
  }
  r.sim_time = sw.time();
  r.ok = !sw.failed();
  r.pucks_extracted = e.extracted;
  r.wall_distance = std::isfinite(e.wall) ? e.wall : -1.0;
  r.escaped = e.escaped;
  r.passed_under = static_cast<int>(std::count(under_ever.begin(), under_ever.end(), true));
  r.lost = e.lost;
  r.stuck = std::any_of(watch.begin(), watch.end(), [](const StuckWatch& s) { return s.stuck; });
  switch (sc.criterion) {
    case SkirtCriterion::Extract:
    case SkirtCriterion::Free:
      r.success = holds(sc.criterion, e, r.pucks);
      break;
    case SkirtCriterion::NotLost:
      r.success = r.passed_under == 0 && e.escaped == 0;
      break;
    case SkirtCriterion::NoLock:
      r.success = !r.stuck;
      break;
  }
  r.success = r.success && r.ok;
  if (r.success &&
      (sc.criterion == SkirtCriterion::Extract || sc.criterion == SkirtCriterion::Free))
    r.time_to_extract = last_bad + static_cast<double>(per_tick) / w.physics.rate;
  return r;
}

SkirtBenchRun runSkirtBench(const std::vector<fs::path>& skirt_files, const SkirtBenchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<const SkirtScenario*> scenarios;
  for (const SkirtScenario& s : skirtScenarios()) {
    if (o.scenarios.empty() ||
        std::find(o.scenarios.begin(), o.scenarios.end(), s.name) != o.scenarios.end())
      scenarios.push_back(&s);
  }
  for (const std::string& name : o.scenarios) {
    if (std::none_of(scenarios.begin(), scenarios.end(),
                     [&](const SkirtScenario* s) { return s->name == name; })) {
      std::string all;
      for (const SkirtScenario& s : skirtScenarios()) all += (all.empty() ? "" : ", ") + s.name;
      throw InputError("--scenario", name, "one of " + all);
    }
  }
  SkirtBenchRun run;
  run.jobs = std::max(1, o.jobs);
  run.trials = o.trials;
  run.seed = o.seed;
  run.fidelity = o.fidelity;
  run.sets = o.sets;
  // Worlds loaded once per skirt and scenario; trials copy them.
  std::vector<desc::WorldDescription> worlds;
  for (const fs::path& file : skirt_files) {
    const std::string abs = fs::absolute(file).string();
    for (const SkirtScenario* sc : scenarios) {
      const fs::path world_file = o.scenario_dir / (sc->name + ".yaml");
      std::vector<desc::Override> overrides = {{"robots.skirt", "'" + abs + "'"},
                                               {"trial.seed", std::to_string(o.seed)},
                                               {"trial.record_rate", "0"},
                                               {"physics.fidelity", o.fidelity}};
      overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
      desc::WorldDescription w = desc::loadWorld(world_file, overrides);
      const std::size_t need = sc->both_drive || sc->other_idle ? 2 : 1;
      if (w.robots.poses.size() < need || w.pucks.poses.size() < (sc->both_drive ? 0u : 1u)) {
        throw InputError(
            world_file.string(), "robots.poses",
            "the scenario's layout: " + std::to_string(need) + " robot pose(s) and puck poses");
      }
      worlds.push_back(std::move(w));
    }
    run.skirts.push_back(worlds.back().robots.skirt_def.name);
    run.skirt_files.push_back(file.string());
  }

  const std::size_t per_skirt = scenarios.size() * static_cast<std::size_t>(o.trials);
  const std::size_t total = skirt_files.size() * per_skirt;
  run.rows.resize(total);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= total) return;
      const std::size_t cell = k / static_cast<std::size_t>(o.trials);
      const int trial = static_cast<int>(k % static_cast<std::size_t>(o.trials));
      try {
        run.rows[k] = runSkirtTrial(worlds[cell], *scenarios[cell % scenarios.size()], trial);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = total;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < run.jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  run.worlds = std::move(worlds);
  run.scenarios = scenarios;
  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

namespace {

// Overhead frames of one trial, start and end side by side, cropped to the bodies' region.
class TrialRenderer {
 public:
  TrialRenderer(const desc::WorldDescription& world, int width) : renderer_(world), width_(width) {
    for (const desc::Visual& v : world.arena.body.visuals)  // the view Renderer::renderOverhead
      for (std::size_t i = 0; i + 2 < v.mesh.positions.size(); i += 3)  // spans
        bounds_.extend(v.pose *
                       Vec3(v.mesh.positions[i], v.mesh.positions[i + 1], v.mesh.positions[i + 2]));
  }

  ImageRgba8 startAndEnd(const desc::WorldDescription& trial_world) {
    sim::World sw(trial_world);
    const render::SceneState start = sensors::sceneOf(sw.physics());
    Eigen::AlignedBox2d region = regionOf(sw);
    while (sw.stepCount() < sw.totalSteps() && !sw.failed()) sw.step();
    const render::SceneState end = sensors::sceneOf(sw.physics());
    region.extend(regionOf(sw));
    const ImageRgba8 a = crop(renderer_.renderOverhead(start, width_), region);
    const ImageRgba8 b = crop(renderer_.renderOverhead(end, width_), region);
    constexpr int kGap = 6;  // px between the two frames
    ImageRgba8 out = ImageRgba8::filled(a.width + kGap + b.width, a.height, Rgba8{0, 0, 0, 255});
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) out.set(x, y, a.at(x, y));
      for (int x = 0; x < b.width; ++x) out.set(a.width + kGap + x, y, b.at(x, y));
    }
    return out;
  }

 private:
  static Eigen::AlignedBox2d regionOf(const sim::World& sw) {
    constexpr double kRobotMargin = 0.17;  // m, beyond a robot's centre (the longest wedge)
    constexpr double kPuckMargin = 0.05;   // m
    Eigen::AlignedBox2d box;
    for (int i = 0; i < sw.robotCount(); ++i) {
      const Vec2 c(sw.robot(i).pose.x, sw.robot(i).pose.y);
      box.extend(c - Vec2::Constant(kRobotMargin));
      box.extend(c + Vec2::Constant(kRobotMargin));
    }
    for (int i = 0; i < sw.puckCount(); ++i) {
      const Vec2 c = sw.puckPosition(i).head<2>();
      box.extend(c - Vec2::Constant(kPuckMargin));
      box.extend(c + Vec2::Constant(kPuckMargin));
    }
    return box;
  }

  // The pixels of `region` (arena metres) in an overhead image: x right, y up.
  ImageRgba8 crop(const ImageRgba8& full, const Eigen::AlignedBox2d& region) const {
    const double sx = full.width / bounds_.sizes().x(), sy = full.height / bounds_.sizes().y();
    const auto clampX = [&](double v) { return std::clamp(static_cast<int>(v), 0, full.width); };
    const auto clampY = [&](double v) { return std::clamp(static_cast<int>(v), 0, full.height); };
    const int x0 = clampX((region.min().x() - bounds_.min().x()) * sx);
    const int x1 = clampX((region.max().x() - bounds_.min().x()) * sx);
    const int y0 = clampY((bounds_.max().y() - region.max().y()) * sy);
    const int y1 = clampY((bounds_.max().y() - region.min().y()) * sy);
    ImageRgba8 out = ImageRgba8::filled(std::max(1, x1 - x0), std::max(1, y1 - y0), Rgba8{});
    for (int y = 0; y < out.height && y0 + y < full.height; ++y)
      for (int x = 0; x < out.width && x0 + x < full.width; ++x)
        out.set(x, y, full.at(x0 + x, y0 + y));
    return out;
  }

  render::Renderer renderer_;
  int width_;
  Eigen::AlignedBox3d bounds_;
};

struct Cell {
  int n = 0;
  int success = 0;
  int lost_trials = 0;
  int escaped_trials = 0;
  int under_trials = 0;
  int stuck = 0;
  int failed = 0;
  double time_sum = 0.0;
  int timed = 0;
  double wall_sum = 0.0;  // m, over trials with every puck on the screen
  int walled = 0;
  int first_success = -1;
  int first_failure = -1;
};

std::string percent(int k, int n) {
  return n > 0 ? fmt("%.0f %%", 100.0 * k / n) : "-";
}

using Cells = std::map<std::pair<std::string, std::string>, Cell>;

// One start|end overhead PNG per cell for its first success and first failure, linked from md.
void writeRenders(const SkirtBenchRun& run, const Cells& cells, const fs::path& out_dir, int width,
                  std::ostream& md) {
  fs::create_directories(out_dir / "renders");
  md << "\n## Renders\n\nOverhead view at the start and at the end of the first successful and "
        "the first failed trial of each cell (trial numbers as in bench.csv).\n\n";
  for (std::size_t c = 0; c < run.worlds.size(); ++c) {
    const SkirtScenario& sc = *run.scenarios[c % run.scenarios.size()];
    const std::string& skirt = run.skirts[c / run.scenarios.size()];
    const Cell& cell = cells.at({skirt, sc.name});
    TrialRenderer tr(run.worlds[c], width);
    md << "- `" << sc.name << "`, `" << skirt << "`:";
    for (const auto& [trial, kind] :
         {std::pair{cell.first_success, "success"}, std::pair{cell.first_failure, "failure"}}) {
      if (trial < 0) continue;
      const std::string name = sc.name + "_" + skirt + "_" + kind + ".png";
      desc::writePngFile(out_dir / "renders" / name,
                         tr.startAndEnd(skirtTrialWorld(run.worlds[c], sc, trial).world));
      md << " [" << kind << " (trial " << trial << ")](renders/" << name << ")";
    }
    md << "\n";
  }
}

}  // namespace

void writeSkirtBench(const SkirtBenchRun& run, const fs::path& out_dir, int render_width) {
  fs::create_directories(out_dir);
  fs::remove(out_dir / "bench.md");
  exp::PartFile csv(out_dir / "bench.csv");
  csv.stream() << "skirt,scenario,trial,ok,success,pucks,pucks_extracted,wall_distance_m,time_to_"
                  "extract_s,lost,passed_under,escaped,stuck,"
                  "approach_angle_rad,approach_offset_m,approach_speed,sim_time_s\n";
  std::vector<std::string> scenario_order;
  Cells cells;
  for (const SkirtTrialResult& r : run.rows) {
    char line[256];
    std::snprintf(
        line, sizeof line, "%s,%s,%d,%d,%d,%d,%d,%.4f,%.4f,%d,%d,%d,%d,%.6f,%.6f,%d,%.4f\n",
        r.skirt.c_str(), r.scenario.c_str(), r.trial, r.ok ? 1 : 0, r.success ? 1 : 0, r.pucks,
        r.pucks_extracted, r.wall_distance, r.time_to_extract, r.lost, r.passed_under, r.escaped,
        r.stuck ? 1 : 0, r.approach_angle, r.approach_offset, r.approach_speed, r.sim_time);
    csv.stream() << line;
    if (std::find(scenario_order.begin(), scenario_order.end(), r.scenario) == scenario_order.end())
      scenario_order.push_back(r.scenario);
    Cell& c = cells[{r.skirt, r.scenario}];
    ++c.n;
    c.success += r.success ? 1 : 0;
    c.lost_trials += r.lost > 0 ? 1 : 0;
    c.escaped_trials += r.escaped > 0 ? 1 : 0;
    c.under_trials += r.passed_under > 0 ? 1 : 0;
    c.stuck += r.stuck ? 1 : 0;
    c.failed += r.ok ? 0 : 1;
    if (r.escaped == 0 && r.pucks > 0) {
      c.wall_sum += r.wall_distance;
      ++c.walled;
    }
    if (r.time_to_extract >= 0) {
      c.time_sum += r.time_to_extract;
      ++c.timed;
    }
    if (r.success && c.first_success < 0) c.first_success = r.trial;
    if (!r.success && c.first_failure < 0) c.first_failure = r.trial;
  }
  csv.commit();

  exp::PartFile md(out_dir / "bench.md");
  std::ostream& m = md.stream();
  m << "# Skirt bench\n\n"
    << run.trials << " trials per skirt and scenario, seed " << run.seed << ", physics.fidelity "
    << run.fidelity;
  for (const desc::Override& set : run.sets) m << ", --set " << set.key << "=" << set.value;
  m << ", " << run.jobs << " thread(s), wall time " << fmt("%.1f", run.wall_time) << " s. Skirts:";
  for (std::size_t i = 0; i < run.skirts.size(); ++i)
    m << (i ? ", " : " ") << "`" << run.skirts[i] << "` (" << run.skirt_files[i] << ")";
  m << ".\n\n## Success rate\n\n| skirt |";
  for (const std::string& s : scenario_order) m << " " << s << " |";
  m << "\n|---|";
  for (std::size_t i = 0; i < scenario_order.size(); ++i) m << "---|";
  m << "\n";
  for (const std::string& skirt : run.skirts) {
    m << "| " << skirt << " |";
    for (const std::string& s : scenario_order) {
      const Cell& c = cells[{skirt, s}];
      m << " " << percent(c.success, c.n) << " |";
    }
    m << "\n";
  }
  m << "\n## Per scenario\n\n| scenario | skirt | success | time to extract (s, mean of successes) "
       "| puck to the wall at the end (mm, mean over trials) | "
       "trials with a puck under a skirt at the end / at some time | trials with a puck off the "
       "screen | robot stuck | physics failures | typical success / failure "
       "(trial) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& s : scenario_order) {
    for (const std::string& skirt : run.skirts) {
      const Cell& c = cells[{skirt, s}];
      m << "| " << s << " | " << skirt << " | " << c.success << "/" << c.n << " | "
        << (c.timed > 0 ? fmt("%.2f", c.time_sum / c.timed) : "-") << " | "
        << (c.walled > 0 ? fmt("%.0f", 1000.0 * c.wall_sum / c.walled) : "-") << " | "
        << c.lost_trials << " / " << c.under_trials << " | " << c.escaped_trials << " | "
        << percent(c.stuck, c.n) << " | " << c.failed << " | "
        << (c.first_success >= 0 ? std::to_string(c.first_success) : "-") << " / "
        << (c.first_failure >= 0 ? std::to_string(c.first_failure) : "-") << " |\n";
    }
  }
  m << "\n## Scenarios and pass criteria\n\n";
  for (const SkirtScenario& sc : skirtScenarios()) {
    if (std::find(scenario_order.begin(), scenario_order.end(), sc.name) == scenario_order.end())
      continue;
    m << "- `" << sc.name << "`: " << sc.what << ". Pass: " << criterionText(sc.criterion) << ".\n";
  }
  if (render_width > 0) writeRenders(run, cells, out_dir, render_width, m);
  md.commit();
}

}  // namespace zt::tools
