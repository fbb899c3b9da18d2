// trial.*: length, seeds, recording and the stuck metric.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

void addTrialKeys(std::vector<KeySpec>& t) {
  t.push_back(
      numberKey("trial.duration", "s",
                "Simulated length of one trial (paper IV-B: hardware trials last 4 minutes)",
                ZT_FIELD(trial.duration), above(0)));
  t.push_back(numberKey(
      "trial.seed", "-",
      "Experiment seed: every random stream (placement, noise, controllers) is derived from "
      "it, the trial index and the robot",
      ZT_FIELD(trial.seed), anyValue()));
  t.push_back(
      numberKey("trial.index", "-",
                "Number of this trial within an experiment, mixed into every derived seed so that "
                "trials differ",
                ZT_FIELD(trial.index), anyValue()));
  t.push_back(numberKey(
      "trial.reposition_pucks_at", "s",
      "Time at which every puck is moved to a fresh seeded random place without overlap (the "
      "paper's perturbation study: its step 2500 = 50 s at one step per 50 Hz tick); 0 = never",
      ZT_FIELD(trial.reposition_pucks_at), atLeast(0)));
  t.push_back(numberKey("trial.record_rate", "Hz",
                        "Rows per body per second written to trace.csv; 0 = no trace",
                        ZT_FIELD(trial.record_rate), atLeast(0)));
  t.push_back(boolKey("trial.control_log",
                      "Write control.csv: per robot and control tick, the readings its controller "
                      "got (L, C, R, Pixy flags), the OC2 branch taken and the setSpeeds sent; "
                      "the field sensors and the Pixy are then read even for a controller that "
                      "reads neither (wander, constant, scripted), which costs time but moves "
                      "nothing",
                      ZT_FIELD(trial.control_log)));
  t.push_back(numberKey("trial.metric_rate", "Hz",
                        "Rows per second of metrics.csv (pucks on the goal of arena.eval)",
                        ZT_FIELD(trial.metric_rate), above(0)));
  t.push_back(
      numberKey("trial.stuck_contact_time", "s",
                "Two robots touching each other for longer than this count as one stuck event",
                ZT_FIELD(trial.stuck_contact_time), above(0)));
  t.push_back(numberKey("trial.stuck_contact_gap", "s",
                        "A break in a robot pair's contact up to this long does not end its run of "
                        "contact (robots shoving each other bounce apart for a tick or two)",
                        ZT_FIELD(trial.stuck_contact_gap), atLeast(0)));
}

}  // namespace zt::desc::detail
