#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <variant>

#include "control/constant.hpp"
#include "control/oc2.hpp"
#include "control/scripted.hpp"
#include "control/wander.hpp"
#include "core/rng.hpp"
#include "core/steps.hpp"
#include "sensors/camera_factory.hpp"
#include "sensors/encoders.hpp"
#include "sensors/pixy_geometry.hpp"
#include "sensors/proximity.hpp"
#include "sim/placement.hpp"

namespace zt::sim {
namespace {

constexpr double kPenetrationLimit = 0.002;  // m, the health target
constexpr double kEscapeTolerance = 0.01;    // m, beyond the walls' inner face (they are 2 cm thick)
constexpr double kBelowScreen = -0.005;      // m, a puck origin this far under z = 0 has fallen

}  // namespace

bool puckEscaped(const Vec3& p, const desc::ArenaDef& arena) {
  // The walls stand arena.wall_offset outside the lit area: a puck on edge against them is home.
  const double t = kEscapeTolerance + arena.wall_offset;
  return p.x() < -t || p.x() > arena.width + t || p.y() < -t || p.y() > arena.height + t ||
         p.z() < kBelowScreen || !p.allFinite();
}

double puckLiftHeight(const desc::BodyDescription& body) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const desc::CollisionShape& s : body.shapes) {
    for (const Vec3& c : sensors::shapeCorners(s)) {
      lo = std::min(lo, c.z());
      hi = std::max(hi, c.z());
    }
  }
  return hi > lo ? 0.5 * (hi - lo) : 0.0;
}

bool puckLifted(const Vec3& p, double lift_height) {
  return p.z() > lift_height;
}

const char* controllerSeedStream(const desc::ControllerDef& def) {
  return std::holds_alternative<ctl::Oc2Params>(def) ? "oc2" : "wander";
}

std::unique_ptr<ctl::Controller> makeController(const desc::ControllerDef& def,
                                                std::uint64_t seed) {
  return std::visit(
      [&](const auto& params) -> std::unique_ptr<ctl::Controller> {
        using T = std::decay_t<decltype(params)>;
        if constexpr (std::is_same_v<T, ctl::ConstantParams>) {
          return std::make_unique<ctl::ConstantController>(params);
        } else if constexpr (std::is_same_v<T, ctl::ScriptedParams>) {
          return std::make_unique<ctl::ScriptedController>(params);
        } else if constexpr (std::is_same_v<T, ctl::WanderParams>) {
          ctl::WanderParams seeded = params;
          seeded.seed = seed;
          return std::make_unique<ctl::WanderController>(seeded);
        } else {
          static_assert(std::is_same_v<T, ctl::Oc2Params>);
          ctl::Oc2Params seeded = params;
          seeded.seed = seed;
          return std::make_unique<ctl::Oc2Controller>(seeded);
        }
      },
      def);
}

struct World::Robot {
  phys::TrackMotor left;
  phys::TrackMotor right;
  std::unique_ptr<ctl::Controller> controller;
  const ctl::Oc2Controller* oc2 = nullptr;  // the same controller when it is OC2 (for its branch)
  Iso3 proximity_in_body = Iso3::Identity();
  sensors::Phototransistors phototransistors;
  sensors::FieldReading field;  // last read
  sensors::PixyFeed pixy;
  std::vector<vision::Block> pixy_blocks;  // last captured frame, every block
  sensors::PixyFrame pixy_frame;           // what the controller got at the last tick
  ctl::Readings readings;                  // what the controller got at the last tick
  ctl::MotorCommand command;
  std::pair<double, double> belts_used{0.0, 0.0};
  bool recovering_before = false;  // the last control tick was a recovery tick
  Rng dropout{0};                  // camera.dropout draws: deriveSeed(.., robot, "pixy.dropout")
};

double Health::liftedPuckFraction() const {
  return puck_ticks > 0 ? static_cast<double>(lifted_puck_ticks) / static_cast<double>(puck_ticks)
                        : 0.0;
}

double Health::depthQuantile(double q) const {
  if (step_depths.empty()) return 0.0;
  std::vector<float> sorted = step_depths;
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  return sorted[k];
}

World::World(const desc::WorldDescription& world, phys::Mode mode, Sensing sensing)
    : desc_(world),
      physics_(std::make_unique<phys::PhysicsWorld>(world.physics, world.arena.body, mode)),
      screen_(std::make_unique<sensors::TvScreen>(desc_.arena)),
      camera_(sensors::makePixyCamera(desc_)),
      pixy_range_(std::make_unique<sensors::PixyRange>(desc_)),
      every_sensor_(sensing == Sensing::kEverySensor) {
  steps_per_control_ =
      static_cast<int>(stepsPerEvent(world.physics.rate, world.robots.control_rate));
  const Placement placement = placeBodies(world);
  const desc::Frame* prox = world.robots.body.findFrame("proximity_front");
  for (std::size_t i = 0; i < placement.robots.size(); ++i) {
    physics_->addRobot(world.robots.body, world.robots.drive, placement.robots[i]);
    // The controller's random stream is named after it ("wander" kept for unchanged traces).
    const desc::ControllerDef& controller = world.robots.controller_per_robot.empty()
                                                ? world.robots.controller
                                                : world.robots.controller_per_robot.at(i);
    const char* stream = controllerSeedStream(controller);
    const auto seed =
        deriveSeed(world.trial.seed, world.trial.index, static_cast<std::int64_t>(i), stream);
    auto r = std::unique_ptr<Robot>(
        new Robot{phys::TrackMotor(world.robots.motor, world.robots.drive.sprocket_radius),
                  phys::TrackMotor(world.robots.motor, world.robots.drive.sprocket_radius),
                  makeController(controller, seed),
                  nullptr,
                  prox ? prox->pose : Iso3::Identity(),
                  sensors::Phototransistors(world, static_cast<int>(i)),
                  {},
                  sensors::PixyFeed(world.camera),
                  {},
                  {},
                  {},
                  {}});
    r->dropout = Rng(deriveSeed(world.trial.seed, world.trial.index,
                                static_cast<std::int64_t>(i), "pixy.dropout"));
    if (std::holds_alternative<ctl::Oc2Params>(controller)) {
      r->oc2 = static_cast<const ctl::Oc2Controller*>(r->controller.get());
    }
    robots_.push_back(std::move(r));
  }
  stuck_.robots.resize(robots_.size());
  puck_footprint_ = footprint(world.pucks.body);
  puck_lift_height_ = puckLiftHeight(world.pucks.body);
  for (const Pose2& p : placement.pucks) physics_->addPuck(world.pucks.body, p);
  if (world.trial.reposition_pucks_at > 0) {
    reposition_step_ = stepsIn(world.trial.reposition_pucks_at, world.physics.rate);
  }
  health_.step_depths.reserve(static_cast<std::size_t>(totalSteps()));
}

World::~World() = default;

void World::replaceCamera(std::unique_ptr<sensors::PixyCamera> camera) {
  camera_ = std::move(camera);
}
std::unique_ptr<sensors::PixyCamera> World::releaseCamera() {
  return std::move(camera_);
}

// What robot i's firmware would read at this tick: encoders, front proximity, field sensors and the
// Pixy's flags. A sensor its controller never reads is left at zero (and costs nothing), unless
// the world was made to read every sensor.
ctl::Readings World::sense(int i, double control_dt) {
  Robot& r = *robots_[static_cast<std::size_t>(i)];
  const Iso3 pose = physics_->robotPose(i);
  const sensors::ProximityReading prox =
      r.controller->readsProximity()
          ? sensors::readProximity(*physics_, i, pose, r.proximity_in_body, {})
          : sensors::ProximityReading{};
  if (every_sensor_ || r.controller->readsFieldSensors()) {
    r.field = r.phototransistors.read(*physics_, *screen_, pose);
  }
  const double t = time();
  if ((every_sensor_ || r.controller->readsCamera()) && r.pixy.frameDue(t)) {
    r.pixy_blocks = camera_->frame(sensors::WorldView{*physics_, desc_}, i);
    if (desc_.camera.dropout > 0.0) {
      std::erase_if(r.pixy_blocks,
                    [&](const vision::Block&) { return r.dropout.uniform() < desc_.camera.dropout; });
    }
    r.pixy.push(sensors::receive(r.pixy_blocks, t, desc_.camera, *pixy_range_));
  }
  r.pixy_frame = r.pixy.current(t);
  ctl::Readings in;
  in.time = time();
  in.dt = control_dt;
  in.encoder_left = sensors::encoderRegister(r.left.encoderCounts());
  in.encoder_right = sensors::encoderRegister(r.right.encoderCounts());
  in.prox_left_leds = prox.left_leds;
  in.prox_right_leds = prox.right_leds;
  in.left = r.field.left;
  in.centre = r.field.centre;
  in.right = r.field.right;
  in.right_now = r.field.right_now;
  in.puck_left = r.pixy_frame.flags.puck_left;
  in.robot_left = r.pixy_frame.flags.robot_left;
  in.robot_right = r.pixy_frame.flags.robot_right;
  return in;
}

// Every control tick: sense -> control -> command the motors, robot by robot. All robots sense the
// same physics state: nothing moves until the next physics step.
void World::controlTick() {
  const double control_dt = steps_per_control_ * physics_->timeStep();
  for (int i = 0; i < robotCount(); ++i) {
    Robot& r = *robots_[static_cast<std::size_t>(i)];
    r.readings = sense(i, control_dt);
    r.command = r.controller->update(r.readings);
    r.left.command(r.command.left);
    r.right.command(r.command.right);
  }
  recordStuck(control_dt);
}

// Recovery episodes from each OC2 controller's branch; robot-robot contact runs from the physics
// manifolds of the last step. A contact run broken for one control tick starts again.
void World::recordStuck(double control_dt) {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = *robots_[i];
    if (r.oc2 == nullptr) continue;
    RobotStuck& s = stuck_.robots[i];
    const bool recovering = r.oc2->lastBranch() == ctl::Oc2Branch::kRecovery;
    if (recovering && !r.recovering_before) ++s.recovery_episodes;
    if (recovering) s.recovery_time += control_dt;
    r.recovering_before = recovering;
  }
  const double now = time();
  const std::vector<std::pair<int, int>> touching = physics_->touchingRobotPairs();
  // Two robots shoving each other lose contact for a tick or two at a time; a run of contact
  // survives breaks up to trial.stuck_contact_gap.
  std::erase_if(contacts_, [&](const auto& c) {
    return now - c.second.last_seen > desc_.trial.stuck_contact_gap;
  });
  for (const auto& pair : touching) {
    auto [it, fresh] = contacts_.try_emplace(pair, ContactRun{now, now, false});
    ContactRun& run = it->second;
    run.last_seen = now;
    if (fresh || run.counted || now - run.since <= desc_.trial.stuck_contact_time) continue;
    run.counted = true;
    ++stuck_.stuck_events;
    ++stuck_.robots[static_cast<std::size_t>(pair.first)].stuck_events;
    ++stuck_.robots[static_cast<std::size_t>(pair.second)].stuck_events;
  }
}

bool World::controlTickNext() const {
  return physics_->stepCount() % steps_per_control_ == 0;
}

const ctl::Readings& World::readings(int i) const {
  return robots_.at(static_cast<std::size_t>(i))->readings;
}

std::optional<ctl::Oc2Branch> World::oc2Branch(int i) const {
  const Robot& r = *robots_.at(static_cast<std::size_t>(i));
  if (r.oc2 == nullptr) return std::nullopt;
  return r.oc2->lastBranch();
}

std::optional<GoalCount> World::goalCount() const {
  const ImageRgba8& mask = desc_.arena.eval_image;
  if (desc_.arena.eval.empty() || mask.width <= 0) return std::nullopt;
  std::vector<Polygon> footprints;
  footprints.reserve(static_cast<std::size_t>(puckCount()));
  for (int i = 0; i < puckCount(); ++i) footprints.push_back(placed(puck_footprint_, puckPose(i)));
  return countOnGoal(footprints, mask, desc_.arena.width, desc_.arena.height);
}

int StuckStats::recoveryEpisodes() const {
  int n = 0;
  for (const RobotStuck& r : robots) n += r.recovery_episodes;
  return n;
}

double StuckStats::recoveryTime() const {
  double t = 0.0;
  for (const RobotStuck& r : robots) t += r.recovery_time;
  return t;
}

// The paper's perturbation: every puck to a fresh random place, clear of the robots as they are
// now.
void World::repositionPucks() {
  std::vector<Pose2> robots;
  for (int i = 0; i < robotCount(); ++i) robots.push_back(robot(i).pose);
  const std::vector<Pose2> poses = placePucksAmongRobots(desc_, robots, puckCount());
  for (int i = 0; i < puckCount(); ++i) physics_->movePuck(i, poses[static_cast<std::size_t>(i)]);
}

void World::step() {
  if (physics_->stepCount() == reposition_step_) repositionPucks();
  if (physics_->stepCount() % steps_per_control_ == 0) controlTick();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = *robots_[i];
    r.belts_used = {r.left.beltSpeed(), r.right.beltSpeed()};
    physics_->setBeltSpeeds(static_cast<int>(i), r.belts_used.first, r.belts_used.second);
  }
  const phys::StepHealth h = physics_->step();
  const double dt = physics_->timeStep();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const phys::TrackTraction t = physics_->traction(static_cast<int>(i));
    robots_[i]->left.step(dt, t.left);
    robots_[i]->right.step(dt, t.right);
  }
  recordHealth(h);
}

void World::recordHealth(const phys::StepHealth& h) {
  ++health_.steps;
  health_.max_penetration = std::max(health_.max_penetration, h.max_penetration);
  health_.max_robot_puck_penetration =
      std::max(health_.max_robot_puck_penetration, h.max_robot_puck_penetration);
  health_.max_puck_screen_penetration =
      std::max(health_.max_puck_screen_penetration, h.max_puck_screen_penetration);
  const double depth = std::max(h.max_robot_puck_penetration, h.max_puck_screen_penetration);
  health_.step_depths.push_back(static_cast<float>(depth));
  if (depth > kPenetrationLimit) ++health_.steps_over_2mm;
  health_.nan_count += h.nan_bodies;
  health_.rejected_contacts += h.rejected_contacts;
  if (physics_->stepCount() % steps_per_control_ != 0) return;
  for (int i = 0; i < physics_->puckCount(); ++i) {
    const Vec3 p = physics_->puckPose(i).translation();
    if (puckEscaped(p, desc_.arena)) health_.escaped_pucks.insert(i);
    if (puckLifted(p, puck_lift_height_)) ++health_.lifted_puck_ticks;
  }
  health_.puck_ticks += physics_->puckCount();
}

int World::liftedPucks() const {
  int n = 0;
  for (int i = 0; i < physics_->puckCount(); ++i)
    n += puckLifted(physics_->puckPose(i).translation(), puck_lift_height_) ? 1 : 0;
  return n;
}

double World::time() const {
  return static_cast<double>(physics_->stepCount()) * physics_->timeStep();
}
std::int64_t World::stepCount() const {
  return physics_->stepCount();
}
std::int64_t World::totalSteps() const {
  return stepsIn(desc_.trial.duration, desc_.physics.rate);
}
int World::robotCount() const {
  return static_cast<int>(robots_.size());
}
int World::puckCount() const {
  return physics_->puckCount();
}

RobotSnapshot World::robot(int i) const {
  const Robot& r = *robots_.at(static_cast<std::size_t>(i));
  const Iso3 pose = physics_->robotPose(i);
  return {Pose2{pose.translation().x(), pose.translation().y(), yawOf(Quat(pose.rotation()))},
          pose.translation().z(), r.left.encoderCounts(), r.right.encoderCounts(), r.command};
}

std::pair<double, double> World::beltSpeedsUsed(int i) const {
  return robots_.at(static_cast<std::size_t>(i))->belts_used;
}

const sensors::FieldReading& World::fieldReading(int i) const {
  return robots_.at(static_cast<std::size_t>(i))->field;
}

const std::vector<vision::Block>& World::pixyBlocks(int i) const {
  return robots_.at(static_cast<std::size_t>(i))->pixy_blocks;
}

const sensors::PixyFrame& World::pixyFrame(int i) const {
  return robots_.at(static_cast<std::size_t>(i))->pixy_frame;
}

Pose2 World::puckPose(int i) const {
  const Iso3 pose = physics_->puckPose(i);
  return {pose.translation().x(), pose.translation().y(), yawOf(Quat(pose.rotation()))};
}

Vec3 World::puckPosition(int i) const {
  return physics_->puckPose(i).translation();
}

std::uint64_t World::stateHash() const {
  std::uint64_t h = physics_->stateHash();
  for (const auto& r : robots_) {
    for (double v :
         {r->left.beltSpeed(), r->right.beltSpeed(), r->left.beltTravel(), r->right.beltTravel()}) {
      std::uint64_t bits;
      static_assert(sizeof bits == sizeof v);
      std::memcpy(&bits, &v, sizeof v);
      h = (h ^ bits) * 0x100000001B3ull;
    }
  }
  return h;
}

}  // namespace zt::sim
