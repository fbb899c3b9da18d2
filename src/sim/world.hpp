#pragma once
// sim::World owns everything live in one trial: the physics world, each robot's motors, sensors
// and controller. step() is the whole loop, in one place:
//   every control tick (robots.control_rate): sense -> control -> command motors
//   every physics step (physics.rate):        belts -> Bullet step -> motors take their load
// Built fresh from the description for every trial (Bullet is only deterministic that way).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "control/controller.hpp"
#include "control/oc2.hpp"
#include "description/world_description.hpp"
#include "physics/motor.hpp"
#include "physics/physics_world.hpp"
#include "sensors/phototransistor.hpp"
#include "sensors/pixy.hpp"
#include "sim/goal_metric.hpp"

namespace zt::sim {

// The name of the random stream a robot's controller is seeded from: "oc2" for OC2, "wander"
// otherwise (deriveSeed(trial seed, trial, robot, name)).
const char* controllerSeedStream(const desc::ControllerDef& def);

// The health check's escape: a puck origin beyond the walls' inner face (the lit area grown by
// arena.wall_offset) by more than 1 cm, under the screen, or not finite.
bool puckEscaped(const Vec3& p, const desc::ArenaDef& arena);

// Half a puck's collision height (m): a puck lying on the screen has its origin, the centre of its
// base, at z = 0; one lying on another of its kind at a whole height.
double puckLiftHeight(const desc::BodyDescription& body);
// Whether a puck whose origin is at p is off the screen's plane: on another puck, on a robot, or
// tipped onto an edge (docs/health.md, "Pucks off the screen's plane").
bool puckLifted(const Vec3& p, double lift_height);

// The controller a robot runs, from its world definition; `seed` seeds its random streams (the
// simulator derives it from controllerSeedStream).
std::unique_ptr<ctl::Controller> makeController(const desc::ControllerDef& def, std::uint64_t seed);

// Numerical health of a trial so far (issue targets: 0 escaped, 0 NaN, penetration <= 2 mm in
// 99.9 % of steps).
struct Health {
  std::int64_t steps = 0;
  double max_penetration = 0.0;              // m, any pair, any step
  double max_robot_puck_penetration = 0.0;   // m
  double max_puck_screen_penetration = 0.0;  // m
  std::int64_t steps_over_2mm = 0;           // steps whose robot-puck or puck-screen depth > 2 mm
  std::vector<float> step_depths;            // m, per step max(robot-puck, puck-screen) depth
  std::set<int> escaped_pucks;               // left the screen area or fell below it
  int nan_count = 0;                         // non-finite body states seen (the trial stops)
  std::int64_t rejected_contacts = 0;        // contact points dropped as deeper than possible
  // Pucks off the screen's plane (puckLifted), sampled at every control tick.
  std::int64_t puck_ticks = 0;           // pucks x control ticks sampled
  std::int64_t lifted_puck_ticks = 0;    // of them, lifted
  double depthQuantile(double q) const;  // m, e.g. q = 0.999
  double liftedPuckFraction() const;     // lifted_puck_ticks / puck_ticks (0 before any tick)
};

struct RobotSnapshot {
  Pose2 pose;
  double z = 0.0;                 // m, body-frame origin height (0 when level on the screen)
  std::int64_t encoder_left = 0;  // counts, unwrapped
  std::int64_t encoder_right = 0;
  ctl::MotorCommand command;  // last setSpeeds
};

// Getting stuck (the paper's hardware notes: "robots stuck together" is the main failure), counted
// at every control tick.
struct RobotStuck {
  int recovery_episodes = 0;   // runs of consecutive OC2 recovery ticks (Algorithm 1 lines 3-4)
  double recovery_time = 0.0;  // s, control ticks spent in recovery x the control interval
  int stuck_events = 0;        // robot-robot stuck events this robot was part of
};

struct StuckStats {
  int stuck_events = 0;  // robot pairs in contact continuously for > trial.stuck_contact_time,
                         // one per uninterrupted contact
  std::vector<RobotStuck> robots;
  int recoveryEpisodes() const;
  double recoveryTime() const;  // s, summed over robots
};

// Which sensors a control tick reads. Firmware reads what its controller uses, and a sensor
// nobody reads costs nothing; a control log (trial.control_log) or a benchmark of the sensors
// wants every reading, whatever the controller. "Every" means what control.csv records, the
// phototransistors and the Pixy: the front proximity sensors stay read only for a controller whose
// readsProximity() is true.
enum class Sensing { kWhatControllersRead, kEverySensor };

class World {
 public:
  explicit World(const desc::WorldDescription& world, phys::Mode mode = phys::Mode::Full,
                 Sensing sensing = Sensing::kWhatControllersRead);
  ~World();

  void step();  // one physics step
  // The camera the robots' Pixies see through from now on (the world's camera.mode makes the
  // first): `zumotwin bench` wraps that one to time it without a second camera beside it.
  void replaceCamera(std::unique_ptr<sensors::PixyCamera> camera);
  std::unique_ptr<sensors::PixyCamera> releaseCamera();
  bool failed() const { return health_.nan_count > 0; }
  double time() const;  // s, steps * dt
  std::int64_t stepCount() const;
  std::int64_t totalSteps() const;  // steps in trial.duration

  int robotCount() const;
  int puckCount() const;
  RobotSnapshot robot(int i) const;
  // Belt speeds (m/s, left and right) that the last physics step was given.
  std::pair<double, double> beltSpeedsUsed(int i) const;
  Pose2 puckPose(int i) const;
  Vec3 puckPosition(int i) const;  // m, z included
  const Health& health() const { return health_; }
  std::uint64_t stateHash() const;  // physics state and motor states
  const phys::PhysicsWorld& physics() const { return *physics_; }
  const desc::WorldDescription& description() const { return desc_; }
  // The phototransistor reading robot i's controller got at the last control tick.
  const sensors::FieldReading& fieldReading(int i) const;
  const StuckStats& stuck() const { return stuck_; }
  // What robot i's controller was given at the last control tick, and (OC2 only) the line of
  // Algorithm 1 that answered it.
  const ctl::Readings& readings(int i) const;
  std::optional<ctl::Oc2Branch> oc2Branch(int i) const;
  // True when the next step() starts with a control tick.
  bool controlTickNext() const;
  // Pucks off the screen's plane now (puckLifted).
  int liftedPucks() const;
  // Pucks on the arena.eval goal mask now; nullopt without arena.eval.
  std::optional<GoalCount> goalCount() const;
  // Every block of the last frame robot i's Pixy captured (before the transfer limit and range).
  const std::vector<vision::Block>& pixyBlocks(int i) const;
  // The frame robot i's controller got at the last control tick (the one the latency picks).
  const sensors::PixyFrame& pixyFrame(int i) const;

 private:
  struct Robot;
  ctl::Readings sense(int i, double control_dt);
  void controlTick();
  void recordHealth(const phys::StepHealth& h);
  void recordStuck(double control_dt);
  void repositionPucks();

  desc::WorldDescription desc_;
  std::unique_ptr<phys::PhysicsWorld> physics_;
  std::unique_ptr<sensors::TvScreen> screen_;    // reads desc_.arena (its field image)
  std::unique_ptr<sensors::PixyCamera> camera_;  // one for all robots (frames are independent)
  std::unique_ptr<sensors::PixyRange> pixy_range_;
  std::vector<std::unique_ptr<Robot>> robots_;
  int steps_per_control_ = 1;
  double puck_lift_height_ = 0.0;      // m, origin height above which a puck counts as lifted
  bool every_sensor_ = false;          // Sensing::kEverySensor
  std::int64_t reposition_step_ = -1;  // physics step before which every puck moves; -1 = never
  Health health_;
  StuckStats stuck_;
  struct ContactRun {
    double since = 0.0;      // s, when the run of contact began
    double last_seen = 0.0;  // s, the last control tick the pair touched
    bool counted = false;    // already a stuck event
  };
  std::map<std::pair<int, int>, ContactRun> contacts_;  // robot pairs in a run of contact
  Polygon puck_footprint_;                              // body frame, m
};

}  // namespace zt::sim
