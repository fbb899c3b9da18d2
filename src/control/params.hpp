#pragma once
// Parameters of the controllers (calibration controllers, Orbital Construction 2.0), as plain
// structs the world file maps onto (robots.controller.*). Units: motor commands are
// Zumo32U4Motors::setSpeeds units (-400..400).
#include <cstdint>
#include <vector>

namespace zt::ctl {

struct ConstantParams {
  std::int16_t left = 0;   // setSpeeds units
  std::int16_t right = 0;  // setSpeeds units
};

struct ScriptStep {
  double t = 0.0;          // s since trial start; the command holds until the next step's t
  std::int16_t left = 0;   // setSpeeds units
  std::int16_t right = 0;  // setSpeeds units
};

struct ScriptedParams {
  std::vector<ScriptStep> steps;  // strictly increasing t; before the first step: (0, 0)
};

// Drive, and turn away at random from what the front proximity sensors see (walls, robots).
struct WanderParams {
  std::int16_t cruise = 300;        // setSpeeds units, forward command when the way is clear
  std::int16_t turn = 250;          // setSpeeds units, per-track magnitude while spinning away
  std::uint8_t obstacle_level = 3;  // proximity counts (0..6) at or above which a turn starts
  double turn_min = 0.3;            // s, shortest turn-away
  double turn_max = 1.2;            // s, longest turn-away
  double random_turn_rate = 0.2;    // 1/s, Poisson rate of spontaneous turns in the open
  std::uint64_t seed = 0;  // set per robot by the simulator: deriveSeed(.., robot, "wander")
};

// What the firmware knows about its own drive, to turn a (v, omega) twist into setSpeeds
// (drive.hpp). Calibration constants only: the simulator's motor and contact models are not visible
// from here.
struct DriveCalibration {
  double gauge = 0.085;               // m, track centre-to-centre (docs/hardware.md §2: RadonUlzer
                                      // WHEEL_BASE 85, Pet-Mk-IV wheel_axis_width 0.085)
  double steering_efficiency = 0.77;  // 0..1, share of the track-speed difference that becomes yaw
                                      // (skid-steer slip; the twin's robots.drive default)
  double full_speed = 0.65;           // m/s, belt speed at setSpeeds +-400 (75:1 HP gearmotors on
                                      // 4 x NiMH under load, docs/hardware.md §3 and §15)
};

// Orbital Construction 2.0 (Vardy & Ibrahim, Algorithm 1), oc2.hpp. SI units, omega > 0 turns left.
struct Oc2Params {
  // Orderings (bits of Algorithm 1 lines 5-16) in which the robot veers left: for a puck seen on
  // the left (PUCK_MASK), and to align with the field (ALIGN_MASK). Bits 0..5; higher bits are
  // unused.
  std::uint8_t puck_mask = 13;   // bits {0, 2, 3}: paper §III, best of the 64 x 64 sweep
  std::uint8_t align_mask = 18;  // bits {1, 4}: paper §III
  // Speeds. v_max makes one 50 Hz control tick (the default robots.control_rate) one step of the
  // 2D simulator: 2 px x 1.729 mm/px x 50 Hz = 0.173 m/s (docs/peer-2d-simulator.md §1). The turn
  // rate is not published for the robots. The 2D simulator's 0.125 rad per step would be
  // 6.25 rad/s, but on the robot's co-linear, queued sensors (a few mm footprint each) that turn
  // makes Algorithm 1 follow the goal band counter-clockwise, against the paper's "clockwise
  // pattern around the structure"; 2.5-3.5 rad/s orbits clockwise and off the band from every
  // start, in the kinematic model (`zumotwin kinematic`) and in the twin, and 3.0 is the middle
  // of that range (docs/oc2-diagnosis.md §6, §7: chosen by the orbit, then the gathering was
  // measured). Feasible on the tracks: the track-speed half-difference is
  // omega * gauge / (2 * steering_efficiency) = 0.166 m/s, so the outer track runs at 0.339 m/s
  // (setSpeeds 208 of 400 at 0.65 m/s full speed) and the inner one at 0.007 m/s (5). Straight
  // driving at v_max is 27 % duty.
  double v_max = 0.173;         // m/s, forward speed of the veer actions
  double omega_max = 3.0;       // rad/s, turn rate of the veer actions (6.25 before 14 Dec 2026)
  double slow_fraction = 0.25;  // of v_max, the "go slowly forwards" action (paper line 25)
  // "R indicates black" (line 17) means right < black_threshold. The goal band is exactly 0 in the
  // field and calibrated black reads ~0 (the RC timeout); 0.05 sits above calibration noise and the
  // 8-bit field step (1/255), and below every field value outside the band except the last
  // 0.05 x d_max = 3.6 cm before the corners farthest from the goal (f = 1 - d/d_max, §9.4),
  // where veering left away from the corner is harmless.
  double black_threshold = 0.05;  // calibrated 0..1
  // false: line 17 as the paper writes it (R black and C >= L). true: the authors' 2D simulator's
  // goal rule (C black -> veer left, docs/peer-2d-simulator.md §8), for comparison.
  bool simulator_goal_rule = false;
  // Which reading line 17's "R indicates black" tests. false: R itself, the queued right sensor
  // (the paper's text: L and R come from the queues). true: the right outer sensor as read this
  // tick (the order of lines 5-16 still uses the queued R). The paper does not say which its
  // firmware tests. true is the default because with the queued R a robot whose right sensor
  // meets the band keeps turning into it for the queue's 6 ticks, and the clockwise band-following
  // of line 17 is lost (docs/oc2-diagnosis.md §5-§7). Unused when simulator_goal_rule is set (that
  // rule does not test R).
  bool black_from_current_right = true;
  // Recovery (lines 1-4): if none of L, C, R has moved by more than recovery_change (max - min)
  // over the last recovery_window, start (or restart) the recovery timer of recovery_duration;
  // while it runs, reverse with a (v, omega) drawn once per recovery. Unpublished; defaults EST:
  bool recovery = true;            // false drops lines 1-4, as the 2D simulator does (§5)
  double recovery_window = 2.0;    // s; a robot moving at v_max covers 0.35 m (5 skirt radii) in
                                   // it, a jam costs at most 2 s of a 240 s trial; 100 ticks at
                                   // 50 Hz, clamped to kOc2HistoryTicks - 1 ticks (oc2.hpp)
  double recovery_change = 0.02;   // calibrated 0..1; 5 steps of the 8-bit field, above the 1/1000
                                   // readCalibrated step and sensor noise (EST ~0.01), while the
                                   // field's gradient (1/d_max = 1.4 per m) changes a reading by
                                   // 0.02 within 15 mm of travel up or down it
  double recovery_duration = 0.5;  // s; with the speeds below the robot backs 43-87 mm (mean
                                   // 65 mm, the 2D simulator's disabled backup was 20 steps of
                                   // 2 px = 69 mm, controllers.hpp @ c37c73a)
  double recovery_speed_min = 0.0865;  // m/s, reverse speed magnitude, uniform in [min, max]:
  double recovery_speed_max = 0.173;   //   0.5 v_max .. v_max (the disabled backup used -v_max)
  double recovery_omega_min = -3.125;  // rad/s, uniform in [min, max]: half the 2D simulator's
  double recovery_omega_max = 3.125;   //   turn rate, a heading change of up to +-90 deg over the
                                       //   recovery
  DriveCalibration drive;              // (v, omega) -> setSpeeds
  std::uint64_t seed = 0;              // set per robot by the simulator; drives the recovery draws
};

}  // namespace zt::ctl
