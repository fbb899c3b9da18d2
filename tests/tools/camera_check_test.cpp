// The geometric Pixy agrees with the rendered one (OSMesa: label gl).
#include "tools/camera_check.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "description/world_loader.hpp"
#include "support/published_line.hpp"

namespace zt::tools {
namespace {

TEST(CameraCheck, GeometricAndRenderedFlagsAgreeOnAtLeast95PercentOfFrames) {
  const desc::WorldDescription w = zt::test::publishedLine({{"camera.mode", "rendered"}});
  const CameraCheckResult r = runCameraCheck(w, 1.0);
  EXPECT_EQ(r.frames, 4 * 50);
  EXPECT_GE(r.agreement(), 0.95);
  int reasons = 0;
  for (const auto& [why, n] : r.reasons) reasons += n;
  EXPECT_EQ(reasons, static_cast<int>(r.disagreements.size()));  // every disagreement explained
  EXPECT_GT(r.set_rendered[0], 0);                               // pucks are seen at all
  std::ostringstream out;
  printCameraCheck(out, r);
  EXPECT_NE(out.str().find("puck_left"), std::string::npos);
}

}  // namespace
}  // namespace zt::tools
