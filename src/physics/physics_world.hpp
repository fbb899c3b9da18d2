#pragma once
// The only Bullet user. A btDiscreteDynamicsWorld (rigid bodies, not btMultiBody: its solver
// overwrites custom friction directions) holding the static TV arena, robots (one compound rigid
// body each, tracks driven as conveyor contacts) and pucks. Callers see small integer ids only.
// Rebuild from scratch for every trial: Bullet is only bit-reproducible from a fresh world.
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/pose.hpp"
#include "description/world_description.hpp"

namespace zt::phys {

enum class BodyKind : std::uint8_t { Arena, Robot, Puck };

struct BodyRef {
  BodyKind kind = BodyKind::Arena;
  int index = -1;  // robot or puck index; -1 for the arena
};

// Health figures of one step, measured on the contacts the solver was given.
struct StepHealth {
  double max_penetration = 0.0;              // m, deepest contact of any pair
  double max_robot_puck_penetration = 0.0;   // m
  double max_puck_screen_penetration = 0.0;  // m
  int nan_bodies = 0;                        // bodies whose state is not finite after the step
  int rejected_contacts = 0;  // contact points deeper than physics.max_contact_depth, dropped
};

// Forces the ground took from each track last step (N, along the robot's forward axis, positive
// when the ground pushes the robot forward). This is the motor's load.
struct TrackTraction {
  double left = 0.0;
  double right = 0.0;
};

struct RayHit {
  double distance = 0.0;  // m from the ray origin
  BodyRef body;
};

// Bare mode is the benchmark's reference: the same bodies and the same conveyor hook, but none of
// our per-step work (materials, health, traction, NaN checks). step() then returns empty health.
enum class Mode { Full, Bare };

class PhysicsWorld {
 public:
  PhysicsWorld(const desc::PhysicsDef& physics, const desc::BodyDescription& arena,
               Mode mode = Mode::Full);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Places the body frame (URDF root link) at (x, y, z) with the given yaw; returns its index.
  int addRobot(const desc::BodyDescription& body, const desc::DriveDef& drive, const Pose2& pose,
               double z = 0.0);
  int addPuck(const desc::BodyDescription& body, const Pose2& pose, double z = 0.0);
  // Teleports a puck (body frame at (x, y, z), yaw), at rest, with its cached contacts dropped.
  void movePuck(int puck, const Pose2& pose, double z = 0.0);
  // Sets a puck moving as a strike would (m/s in the arena frame; rad/s about the vertical).
  void setPuckVelocity(int puck, const Vec3& linear, double spin);

  // Belt surface speeds (m/s, relative to the robot, positive drives forward) for the next step.
  void setBeltSpeeds(int robot, double left, double right);

  StepHealth step();  // exactly one fixed step of 1 / physics.rate seconds
  double timeStep() const;
  std::int64_t stepCount() const;

  Iso3 robotPose(int robot) const;  // body frame in the arena frame
  Iso3 puckPose(int puck) const;
  Vec3 robotLinearVelocity(int robot) const;   // m/s, of the body-frame origin
  Vec3 robotAngularVelocity(int robot) const;  // rad/s
  Vec3 puckLinearVelocity(int puck) const;
  TrackTraction traction(int robot) const;
  int robotCount() const;
  int puckCount() const;

  // Closest hit along the segment, skipping one robot (the sensor's own body) when given.
  // Exact uses GJK casts (hits to 0.1 mm; Bullet's default cast misses or hits mm early at this
  // scale, docs/engineering-notes.md §7); Fast uses the default cast, for cm-resolution sensors.
  enum class RayAccuracy { Exact, Fast };
  std::optional<RayHit> rayCast(const Vec3& from, const Vec3& to,
                                std::optional<int> skip_robot = std::nullopt,
                                RayAccuracy accuracy = RayAccuracy::Exact) const;

  // The bodies other than the screen (and the skipped robot) with a collision shape whose box
  // overlaps [lo, hi]: every body a segment inside [lo, hi] can hit. A cheap test before casting
  // rays that would hit nothing (an empty result allocates nothing).
  std::vector<int> bodiesNear(const Vec3& lo, const Vec3& hi, std::optional<int> skip_robot) const;
  // Whether the segment hits one of `bodies` (from bodiesNear): the hit rayCast would report,
  // without its walk over every body's box; a body the segment passes clear of (its shapes'
  // bounding spheres) is not cast against.
  bool rayHitsAny(const std::vector<int>& bodies, const Vec3& from, const Vec3& to,
                  RayAccuracy accuracy = RayAccuracy::Exact) const;

  // Robot pairs (i < j, sorted) whose bodies had a contact point at distance <= 0 in the last
  // step. Computed from Bullet's manifolds when called (no cost to step()).
  std::vector<std::pair<int, int>> touchingRobotPairs() const;

  // FNV-1a over the bits of every body's transform and velocities: equal hashes, equal states.
  std::uint64_t stateHash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace zt::phys
