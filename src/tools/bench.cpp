#include "tools/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/steps.hpp"
#include "description/world_loader.hpp"
#include "sensors/pixy.hpp"
#include "sensors_rendered/rendered_pixy.hpp"
#include "sim/placement.hpp"
#include "sim/world.hpp"

namespace zt::tools {
namespace {

using Clock = std::chrono::steady_clock;

// The world's own camera, timed: frames and wall seconds spent in them.
class TimedCamera final : public sensors::PixyCamera {
 public:
  explicit TimedCamera(std::unique_ptr<sensors::PixyCamera> inner) : inner_(std::move(inner)) {}
  std::vector<vision::Block> frame(const sensors::WorldView& view, int robot) override {
    const auto t0 = Clock::now();
    std::vector<vision::Block> blocks = inner_->frame(view, robot);
    seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    ++frames_;
    if (auto* g = dynamic_cast<sensors::GeometricPixy*>(inner_.get())) rays_ += g->lastRayCount();
    return blocks;
  }
  double seconds() const { return seconds_; }
  long frames() const { return frames_; }
  long rays() const { return rays_; }
  const sensors::PixyCamera& inner() const { return *inner_; }

 private:
  std::unique_ptr<sensors::PixyCamera> inner_;
  double seconds_ = 0.0;  // s, wall
  long frames_ = 0;
  long rays_ = 0;
};

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Wandering robots read only their proximity sensors and encoders, so the twin takes no Pixy
// frames for them; the camera rows keep the world file's own controller (OC2 in worlds/line.yaml)
// and read every sensor (sim::Sensing::kEverySensor), so a controller that reads no camera is
// timed with its frames all the same.
enum class Drivers { kWander, kWorldController };

desc::WorldDescription benchWorld(const std::filesystem::path& file, const BenchCase& c,
                                  double sim_seconds, const std::vector<desc::Override>& extra,
                                  Drivers drivers, bool rendered = false) {
  std::vector<desc::Override> sets{{"robots.count", std::to_string(c.robots)},
                                   {"pucks.count", std::to_string(c.pucks)},
                                   {"robots.poses", "[]"},
                                   {"pucks.poses", "[]"},
                                   {"trial.duration", std::to_string(sim_seconds)}};
  if (drivers == Drivers::kWander) sets.push_back({"robots.controller", "{type: wander}"});
  if (rendered) sets.push_back({"camera.mode", "rendered"});
  sets.insert(sets.end(), extra.begin(), extra.end());
  return desc::loadWorld(file, sets);
}

}  // namespace

std::vector<BenchRow> runBenchmark(const std::filesystem::path& world_file,
                                   const std::vector<BenchCase>& cases, double sim_seconds,
                                   const std::vector<desc::Override>& extra) {
  std::vector<BenchRow> rows;
  for (const BenchCase& c : cases) {
    const desc::WorldDescription world =
        benchWorld(world_file, c, sim_seconds, extra, Drivers::kWander);
    sim::World full(world);
    // The scene as loaded: --set may have changed the counts of the case.
    const BenchCase scene{full.robotCount(), full.puckCount()};
    phys::PhysicsWorld bare(world.physics, world.arena.body, phys::Mode::Bare);
    const sim::Placement placement = sim::placeBodies(world);
    for (const Pose2& p : placement.robots) bare.addRobot(world.robots.body, world.robots.drive, p);
    for (const Pose2& p : placement.pucks) bare.addPuck(world.pucks.body, p);
    // The two loops take turns, a simulated second each: this machine's speed drifts by tens of
    // percent within minutes, and alternating lets both see the same drift, so their ratio (the
    // overhead) holds still while the absolute figures move.
    const std::int64_t steps = full.totalSteps();
    const std::int64_t chunk = stepsPerEvent(world.physics.rate, 1.0);
    std::vector<float> belts;  // per step of the chunk, per robot: left, right (m/s) as the full
    belts.reserve(static_cast<std::size_t>(chunk * scene.robots * 2));  // run set them
    double full_s = 0.0, bare_s = 0.0;
    for (std::int64_t first = 0; first < steps; first += chunk) {
      const std::int64_t n = std::min(chunk, steps - first);
      belts.clear();
      const auto t0 = Clock::now();
      for (std::int64_t s = 0; s < n; ++s) {
        full.step();
        for (int i = 0; i < scene.robots; ++i) {
          const auto [l, r] = full.beltSpeedsUsed(i);
          belts.push_back(static_cast<float>(l));
          belts.push_back(static_cast<float>(r));
        }
      }
      const auto t1 = Clock::now();
      std::size_t k = 0;
      for (std::int64_t s = 0; s < n; ++s) {
        for (int i = 0; i < scene.robots; ++i, k += 2) {
          bare.setBeltSpeeds(i, belts[k], belts[k + 1]);
        }
        bare.step();
      }
      const auto t2 = Clock::now();
      full_s += seconds(t0, t1);
      bare_s += seconds(t1, t2);
    }

    BenchRow row;
    row.scene = scene;
    row.sim_seconds = full.time();
    row.full_rtf = row.sim_seconds / full_s;
    row.bare_rtf = row.sim_seconds / bare_s;
    row.overhead = full_s / bare_s;
    row.us_per_step = 1e6 * full_s / static_cast<double>(steps);
    rows.push_back(row);
  }
  return rows;
}

namespace {

// Steps both worlds to their end, a simulated second each in turn; returns the wall seconds
// each took.
std::pair<double, double> alternate(sim::World& a, sim::World& b, double rate_a, double rate_b) {
  const std::int64_t chunk_a = stepsPerEvent(rate_a, 1.0);
  const std::int64_t chunk_b = stepsPerEvent(rate_b, 1.0);
  double a_s = 0.0, b_s = 0.0;
  std::int64_t done_a = 0, done_b = 0;
  while (done_a < a.totalSteps() || done_b < b.totalSteps()) {
    const auto t0 = Clock::now();
    for (std::int64_t s = 0; s < chunk_a && done_a < a.totalSteps(); ++s, ++done_a) a.step();
    const auto t1 = Clock::now();
    for (std::int64_t s = 0; s < chunk_b && done_b < b.totalSteps(); ++s, ++done_b) b.step();
    const auto t2 = Clock::now();
    a_s += seconds(t0, t1);
    b_s += seconds(t1, t2);
  }
  return {a_s, b_s};
}

FidelityBenchRow fidelityRow(std::string scene, const desc::WorldDescription& full_world,
                             const desc::WorldDescription& fast_world, sim::Sensing sensing) {
  sim::World full(full_world, phys::Mode::Full, sensing);
  sim::World fast(fast_world, phys::Mode::Full, sensing);
  const auto [full_s, fast_s] =
      alternate(full, fast, full_world.physics.rate, fast_world.physics.rate);
  FidelityBenchRow row;
  row.scene = std::move(scene);
  row.sim_seconds = full.time();
  row.full_rtf = full.time() / full_s;
  row.fast_rtf = fast.time() / fast_s;
  row.speedup = full_s / fast_s;
  return row;
}

}  // namespace

std::vector<FidelityBenchRow> runFidelityBenchmark(const std::filesystem::path& world_file,
                                                   const std::vector<BenchCase>& cases,
                                                   double sim_seconds,
                                                   const std::vector<desc::Override>& extra) {
  std::vector<desc::Override> fast_extra = extra;
  fast_extra.push_back({"physics.fidelity", "fast"});
  std::vector<FidelityBenchRow> rows;
  for (const BenchCase& c : cases) {
    const auto full = benchWorld(world_file, c, sim_seconds, extra, Drivers::kWander);
    const auto fast = benchWorld(world_file, c, sim_seconds, fast_extra, Drivers::kWander);
    rows.push_back(fidelityRow(
        std::to_string(full.robots.count) + " / " + std::to_string(full.pucks.count) + " wander",
        full, fast, sim::Sensing::kWhatControllersRead));
  }
  const auto full =
      benchWorld(world_file, BenchCase{}, sim_seconds, extra, Drivers::kWorldController);
  const auto fast =
      benchWorld(world_file, BenchCase{}, sim_seconds, fast_extra, Drivers::kWorldController);
  rows.push_back(fidelityRow(std::to_string(full.robots.count) + " / " +
                                 std::to_string(full.pucks.count) + " world's controller",
                             full, fast, sim::Sensing::kWhatControllersRead));
  return rows;
}

void printFidelityBenchTable(std::ostream& out, const std::vector<FidelityBenchRow>& rows) {
  out << "| scene | simulated s | full RTF | fast RTF | fast / full |\n"
      << "|---|---|---|---|---|\n";
  char line[240];
  for (const FidelityBenchRow& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %.0f | %.1fx | %.1fx | %.2fx |\n", r.scene.c_str(),
                  r.sim_seconds, r.full_rtf, r.fast_rtf, r.speedup);
    out << line;
  }
}

CameraBenchRow runCameraBenchmark(const std::filesystem::path& world_file, bool rendered,
                                  double sim_seconds, const std::vector<desc::Override>& extra) {
  const desc::WorldDescription world =
      benchWorld(world_file, BenchCase{}, sim_seconds, extra, Drivers::kWorldController, rendered);
  sim::World trial(world, phys::Mode::Full, sim::Sensing::kEverySensor);
  // The trial's own camera, timed where the robots call it (a second camera beside it would
  // render every frame twice, in two GL contexts that slow each other down).
  auto timed_owner = std::make_unique<TimedCamera>(trial.releaseCamera());
  TimedCamera& timed = *timed_owner;
  trial.replaceCamera(std::move(timed_owner));
  double trial_s = 0.0;
  for (std::int64_t s = 0; s < trial.totalSteps(); ++s) {
    const auto t0 = Clock::now();
    trial.step();
    trial_s += seconds(t0, Clock::now());
  }
  const double camera_s = timed.seconds();
  const long frames = timed.frames(), rays = timed.rays();
  const sensors::PixyCamera* camera = &timed.inner();
  CameraBenchRow row;
  row.mode = rendered ? "rendered" : "geometric";
  row.sim_seconds = trial.time();
  row.rtf = row.sim_seconds / trial_s;
  row.us_per_frame = frames ? 1e6 * camera_s / static_cast<double>(frames) : 0.0;
  row.rays_per_frame = frames ? static_cast<double>(rays) / static_cast<double>(frames) : 0.0;
  if (auto* r = dynamic_cast<const sensors::RenderedPixy*>(camera))
    row.render_share = r->frames() ? static_cast<double>(r->renders()) / r->frames() : 0.0;
  return row;
}

void printCameraBenchTable(std::ostream& out, const std::vector<CameraBenchRow>& rows) {
  out << "| camera.mode | simulated s | trial RTF (camera on) | camera us/frame | rays/frame | "
         "frames rendered |\n"
      << "|---|---|---|---|---|---|\n";
  char line[220];
  for (const CameraBenchRow& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %.0f | %.2fx | %.0f | %.1f | %s |\n", r.mode.c_str(),
                  r.sim_seconds, r.rtf, r.us_per_frame, r.rays_per_frame,
                  r.mode == "rendered"
                      ? (std::to_string(static_cast<int>(100 * r.render_share)) + " %").c_str()
                      : "-");
    out << line;
  }
}

void printBenchTable(std::ostream& out, const std::vector<BenchRow>& rows) {
  out << "| robots / pucks | simulated s | zumotwin RTF | bare Bullet RTF | overhead | us/step |\n"
      << "|---|---|---|---|---|---|\n";
  char line[200];
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "| %d / %d | %.0f | %.1fx | %.1fx | %.2fx | %.0f |\n",
                  r.scene.robots, r.scene.pucks, r.sim_seconds, r.full_rtf, r.bare_rtf, r.overhead,
                  r.us_per_step);
    out << line;
  }
}

}  // namespace zt::tools
