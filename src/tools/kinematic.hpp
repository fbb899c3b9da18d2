#pragma once
// `zumotwin kinematic`: the world's own controller driving one robot as an ideal unicycle over the
// world's field image, with no physics, no pucks and no other robots. It separates what Algorithm 1
// and the sensor geometry do from what the tracks, the motors' lag and the phototransistor optics
// add (docs/oc2-diagnosis.md §6). Not a simulator of the swarm: nothing touches anything.
//
//   readings: each field sample is the twin's own sensor chain (sensors/phototransistor.hpp)
//             without optics: the screen's luminance at one point, or the mean over a disc of
//             `footprint_radius` (13 points), as the illuminance of a uniform screen, the RC
//             discharge time with the sensor's Gaussian noise, whole microseconds, and the
//             calibrated field value. Off the screen: no light (black).
//   geometry: Robot = the URDF frames of robots.phototransistors.sensors, C the mean of the middle
//             two, L and R the outer ones through the queue of queue_length ticks (as the twin);
//             Simulator = the authors' 2D simulator's triangle (docs/peer-2d-simulator.md §7.1: C
//             0.0726 m ahead, L and R at +-45 deg, 0.0726 m from the centre), all read this tick.
//   motion:   the controller's setSpeeds become ideal belt speeds (setSpeeds / 400 * full_speed),
//             v = mean, omega = difference * steering_efficiency / gauge (the firmware's own
//             DriveCalibration), each through a first-order lag of `lag` seconds; exact unicycle
//             integration per control tick. The robot's centre is held `wall_margin` inside the
//             screen's edge (a stand-in for the walls: it slides along them, it does not jam).
#include <cstdint>
#include <vector>

#include "core/pose.hpp"
#include "description/world_description.hpp"

namespace zt::tools {

enum class SensorGeometry { Robot, Simulator };

struct KinematicOptions {
  SensorGeometry geometry = SensorGeometry::Robot;
  double footprint_radius = 0.0;  // m, disc each field sample averages over; 0 = a point
  double lag = -1.0;          // s, first-order lag of v and omega; < 0 = robots.motor.time_constant
  double duration = 120.0;    // s simulated per start
  double settle = 20.0;       // s at the start not scored (the climb to the goal)
  double wall_margin = 0.05;  // m, the robot's centre stays this far inside the screen edge
};

struct KinematicResult {
  Pose2 start;
  Pose2 end;
  // m/s, mean velocity component clockwise (seen from above) about the goal's centroid (the eval
  // mask's goal pixels), after `settle`.
  double clockwise_speed = 0.0;
  double on_black = 0.0;   // fraction of scored ticks with the robot's centre on a black pixel
  double near_goal = 0.0;  // fraction of scored ticks with the centre within 0.15 m of a goal pixel
};

// The world needs a field image and an eval mask; its robots.controller drives. Start k is robot
// k's streams: its noise from (trial.seed, trial.index, k, "kinematic"), its controller seeded as
// robot k's in a trial.
KinematicResult runKinematic(const desc::WorldDescription& world, const Pose2& start,
                             int start_index, const KinematicOptions& options);

// The four starts used when none is given: below, left-below, right-above and above the goal
// region of the shipped line, facing different ways (m, m, rad).
std::vector<Pose2> defaultKinematicStarts(const desc::WorldDescription& world);

}  // namespace zt::tools
