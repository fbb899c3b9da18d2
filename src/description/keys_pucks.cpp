// pucks.*: how many, their URDF and placement.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

void addPuckKeys(std::vector<KeySpec>& t) {
  t.push_back(numberKey("pucks.count", "-", "Number of pucks (LEGO bricks) in the arena",
                        ZT_FIELD(pucks.count), atLeast(0)));
  t.push_back(
      pathKey("pucks.urdf", "URDF of one puck, shared by every puck", ZT_FIELD(pucks.urdf)));
  t.push_back(
      posesKey("pucks.poses",
               "Start pose of each puck in the arena frame, [x, y] (yaw 0) or [x, y, yaw], one per "
               "puck; an empty list places them at random without overlap, from trial.seed",
               ZT_FIELD(pucks.poses), true));
  t.push_back(numberKey(
      "pucks.min_wall_distance", "m",
      "Random placement keeps each puck at least this far from the arena edge (paper IV-B: "
      "items at least 5 cm from the boundary)",
      ZT_FIELD(pucks.min_wall_distance), atLeast(0)));
}

}  // namespace zt::desc::detail
