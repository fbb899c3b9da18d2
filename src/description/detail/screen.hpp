#pragma once
// Private to description/: the arena's active screen area, read from the URDF's "screen" link.
#include <string>

#include "description/body_description.hpp"

namespace zt::desc::detail {

struct ScreenArea {
  bool ok = false;      // one box collision, axis aligned, top at z = 0, footprint [0, W] x [0, H]
  double width = 0.0;   // m, W (x extent)
  double height = 0.0;  // m, H (y extent)
  std::string problem;  // why not ok, one line
};

// Tolerance on the screen box's top face and footprint corner, m.
inline constexpr double kScreenTolerance = 1e-6;

ScreenArea screenArea(const BodyDescription& arena);

}  // namespace zt::desc::detail
