#include "experiment/trial.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/steps.hpp"
#include "experiment/files.hpp"
#include "experiment/lshape.hpp"
#include "sim/world.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;

// One CSV row built with std::to_chars, whose output is printf's for the same format ("%.*f",
// "%.9g", "%d") but which skips printf's multi-precision path: the trace's rows were 1 % of a
// traced trial's instructions with snprintf. Every CSV a trial writes is built with it.
class CsvRow {
 public:
  CsvRow& fixed(double v, int digits) {
    return put(std::to_chars(at_, end_, v, std::chars_format::fixed, digits));
  }
  CsvRow& general9(double v) {
    return put(std::to_chars(at_, end_, v, std::chars_format::general, 9));
  }
  CsvRow& integer(long long v) { return put(std::to_chars(at_, end_, v)); }
  CsvRow& text(const char* s) {
    while (*s != '\0' && at_ < end_) *at_++ = *s++;
    return *this;
  }
  CsvRow& comma() { return text(","); }
  void writeLine(std::ostream& out) {
    text("\n");
    out.write(line_, at_ - line_);
    at_ = line_;
  }

 private:
  CsvRow& put(std::to_chars_result r) {
    if (r.ec == std::errc()) at_ = r.ptr;
    return *this;
  }
  char line_[200];
  char* at_ = line_;
  char* const end_ = line_ + sizeof line_;
};

void writeTraceRows(std::ostream& out, const sim::World& w) {
  CsvRow row;
  const double t = w.time();
  for (int i = 0; i < w.robotCount(); ++i) {
    const sim::RobotSnapshot r = w.robot(i);
    row.fixed(t, 6).text(",robot,").integer(i).comma().general9(r.pose.x).comma();
    row.general9(r.pose.y).comma().general9(r.z).comma().general9(r.pose.yaw).comma();
    row.integer(r.encoder_left).comma().integer(r.encoder_right).writeLine(out);
  }
  for (int i = 0; i < w.puckCount(); ++i) {
    const Pose2 p = w.puckPose(i);
    row.fixed(t, 6).text(",puck,").integer(i).comma().general9(p.x).comma().general9(p.y).comma();
    row.general9(w.puckPosition(i).z()).comma().general9(p.yaw).text(",,").writeLine(out);
  }
}

void writeControlRows(std::ostream& out, const sim::World& w) {
  CsvRow row;
  for (int i = 0; i < w.robotCount(); ++i) {
    const ctl::Readings& in = w.readings(i);
    const std::optional<ctl::Oc2Branch> branch = w.oc2Branch(i);
    const ctl::MotorCommand cmd = w.robot(i).command;
    row.fixed(in.time, 6).comma().integer(i).comma().fixed(in.left, 4).comma();
    row.fixed(in.centre, 4).comma().fixed(in.right, 4).comma().integer(in.puck_left ? 1 : 0);
    row.comma().integer(in.robot_left ? 1 : 0).comma().integer(in.robot_right ? 1 : 0).comma();
    row.text(branch ? ctl::oc2BranchName(*branch) : "").comma().integer(cmd.left).comma();
    row.integer(cmd.right).writeLine(out);
  }
}

void writeMetricsRow(std::ostream& out, double t, const sim::GoalCount& g) {
  CsvRow row;
  row.fixed(t, 6).comma().integer(g.touching).comma().integer(g.wholly).comma();
  row.general9(g.proportion()).writeLine(out);
}

nlohmann::json stuckJson(const sim::StuckStats& s) {
  nlohmann::json per_robot = nlohmann::json::array();
  for (const sim::RobotStuck& r : s.robots) {
    per_robot.push_back({{"recovery_episodes", r.recovery_episodes},
                         {"recovery_time", r.recovery_time},
                         {"stuck_events", r.stuck_events}});
  }
  return per_robot;
}

nlohmann::json numberOrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::vector<Vec2> finalPuckPositions(const sim::World& w) {
  std::vector<Vec2> out;
  for (int i = 0; i < w.puckCount(); ++i) out.push_back({w.puckPose(i).x, w.puckPose(i).y});
  return out;
}

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << v;
  return s.str();
}

nlohmann::json summaryJson(const desc::WorldDescription& world, const sim::World& w,
                           const TrialResult& r) {
  const sim::Health& h = w.health();
  nlohmann::json j;
  j["world"] = world.file;
  if (!world.profile.empty()) {  // which profile, and its content: runs.csv carries both
    j["profile"] = world.profile;
    j["profile_hash"] = hex(fnv1a(0xcbf29ce484222325ULL, readTextFile(world.profile)));
  }
  j["seed"] = world.trial.seed;
  j["trial_index"] = world.trial.index;
  // The screen's active area, so a reader can check or clip poses without the TV's URDF.
  j["arena_width_m"] = world.arena.width;
  j["arena_height_m"] = world.arena.height;
  j["arena_wall_offset_m"] = world.arena.wall_offset;  // the walls stand this far outside it
  j["status"] = r.ok ? "ok" : "failed";
  if (!r.ok) j["error"] = r.error;
  j["sim_time_s"] = r.sim_time;
  j["steps"] = w.stepCount();
  j["physics_rate_hz"] = world.physics.rate;
  j["physics_fidelity"] = world.physics.fidelity == desc::Fidelity::Fast ? "fast" : "full";
  j["wall_time_s"] = r.wall_time;
  j["real_time_factor"] = r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0;
  j["robots"] = nlohmann::json::array();
  for (int i = 0; i < w.robotCount(); ++i) {
    const sim::RobotSnapshot s = w.robot(i);
    j["robots"].push_back({{"pose", {s.pose.x, s.pose.y, s.pose.yaw}},
                           {"encoders", {s.encoder_left, s.encoder_right}}});
  }
  j["pucks"] = nlohmann::json::array();
  for (int i = 0; i < w.puckCount(); ++i) {
    const Pose2 p = w.puckPose(i);
    j["pucks"].push_back({p.x, p.y});
  }
  j["escaped_pucks"] = h.escaped_pucks.size();
  j["max_penetration_m"] = h.max_penetration;
  j["max_robot_puck_penetration_m"] = h.max_robot_puck_penetration;
  j["max_puck_screen_penetration_m"] = h.max_puck_screen_penetration;
  j["penetration_p999_m"] = h.depthQuantile(0.999);
  j["steps_over_2mm"] = h.steps_over_2mm;
  j["steps_over_2mm_fraction"] =
      h.steps > 0 ? static_cast<double>(h.steps_over_2mm) / static_cast<double>(h.steps) : 0.0;
  j["nan_count"] = h.nan_count;
  j["rejected_contacts"] = h.rejected_contacts;
  j["lifted_puck_fraction"] = h.liftedPuckFraction();
  j["pucks_lifted_at_end"] = w.liftedPucks();
  const std::optional<sim::GoalCount> goal = w.goalCount();
  j["pucks_in_goal"] = goal ? nlohmann::json(goal->touching) : nlohmann::json(nullptr);
  j["pucks_wholly_in_goal"] = goal ? nlohmann::json(goal->wholly) : nlohmann::json(nullptr);
  j["proportion_in_goal"] = goal ? nlohmann::json(goal->proportion()) : nlohmann::json(nullptr);
  // null without an L (a field shape with one polyline): runs.csv then has no such column
  const LShapeMeasures l = measureLShape(world.arena.field_shape, finalPuckPositions(w));
  j[kInteriorShareKey] = numberOrNull(l.interior_share);
  j[kStrokeCoverageKey] = numberOrNull(l.stroke_coverage);
  j["stuck_events"] = w.stuck().stuck_events;
  j["recovery_episodes"] = w.stuck().recoveryEpisodes();
  j["recovery_time"] = w.stuck().recoveryTime();
  j["stuck_per_robot"] = stuckJson(w.stuck());
  j["state_hash"] = hex(r.state_hash);
  return j;
}

}  // namespace

TrialResult runTrial(const desc::WorldDescription& world, const fs::path& out_dir) {
  fs::create_directories(out_dir);
  fs::remove(out_dir / "summary.json");  // an old summary must not outlive a new, unfinished run
  fs::remove(out_dir / "metrics.csv");   // nor old scores a run without arena.eval would not write
  fs::remove(out_dir / "control.csv");
  const auto start = std::chrono::steady_clock::now();
  // control.csv records every reading, including those the controller ignores.
  sim::World w(
      world, phys::Mode::Full,
      world.trial.control_log ? sim::Sensing::kEverySensor : sim::Sensing::kWhatControllersRead);
  const bool tracing = world.trial.record_rate > 0;
  std::optional<PartFile> trace;
  std::int64_t steps_per_record = 1;
  if (tracing) {
    trace.emplace(out_dir / "trace.csv");
    trace->stream() << "t,kind,index,x,y,z,yaw,encoder_left,encoder_right\n";
    steps_per_record = stepsPerEvent(world.physics.rate, world.trial.record_rate);
  }
  std::optional<PartFile> control;
  if (world.trial.control_log) {
    control.emplace(out_dir / "control.csv");
    control->stream() << "t,robot,left,centre,right,puck_left,robot_left,robot_right,branch,"
                         "set_left,set_right\n";
  }
  const bool scoring = w.goalCount().has_value();
  std::optional<PartFile> metrics;
  std::int64_t steps_per_metric = 1;
  if (scoring) {
    metrics.emplace(out_dir / "metrics.csv");
    metrics->stream() << "time,pucks_in_goal,pucks_wholly_in_goal,proportion_in_goal\n";
    steps_per_metric = stepsPerEvent(world.physics.rate, world.trial.metric_rate);
  }
  const std::int64_t total = w.totalSteps();
  TrialResult result;
  for (std::int64_t s = 0; s < total && !w.failed(); ++s) {
    if (tracing && s % steps_per_record == 0) writeTraceRows(trace->stream(), w);
    if (scoring && s % steps_per_metric == 0)
      writeMetricsRow(metrics->stream(), w.time(), *w.goalCount());
    const bool ticking = w.controlTickNext();
    w.step();
    if (control && ticking) writeControlRows(control->stream(), w);
  }
  if (tracing && !w.failed()) writeTraceRows(trace->stream(), w);
  if (scoring && !w.failed()) writeMetricsRow(metrics->stream(), w.time(), *w.goalCount());
  if (w.failed()) {
    result.ok = false;
    result.error = "non-finite body state at step " + std::to_string(w.stepCount());
  }
  result.sim_time = w.time();
  result.state_hash = w.stateHash();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (tracing) trace->commit();
  if (control) control->commit();
  if (scoring) metrics->commit();
  PartFile summary(out_dir / "summary.json");
  summary.stream() << summaryJson(world, w, result).dump(2) << "\n";
  summary.commit();
  return result;
}

}  // namespace zt::exp
