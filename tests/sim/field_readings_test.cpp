// The world's control tick reads the phototransistors into ctl::Readings (L, C, R).
#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sensors/png_writer.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

// One still robot on a field whose left half is black and right half white. Its constant controller
// reads no field sensors, so the tests make the world read every sensor.
desc::WorldDescription onHalfField(const std::string& pose) {
  const auto png =
      zt::testing::writePng("sim_half.png", 16, 4, [](int c, int) { return c < 8 ? 0 : 255; });
  return zt::test::publishedLine({
      {"robots.count", "1"},
      {"robots.poses", "[" + pose + "]"},
      {"robots.controller", "{type: constant, left: 0, right: 0}"},
      {"pucks.count", "0"},
      {"arena.field", png.string()},
      {"arena.eval", "\"\""},  // line.yaml's goal mask is 960 x 540
  });
}

TEST(FieldReadings, TheControlTickReadsCentreAndQueuedSidesFromTheScreen) {
  World white(onHalfField("[1.2, 0.464, 0.0]"), phys::Mode::Full, Sensing::kEverySensor);
  white.step();
  EXPECT_GT(white.fieldReading(0).centre,
            0.95f);  // the robot's own body does not shade its sensors
  EXPECT_GT(white.fieldReading(0).left, 0.95f);
  EXPECT_GT(white.fieldReading(0).right, 0.95f);
  World black(onHalfField("[0.4, 0.464, 0.0]"), phys::Mode::Full, Sensing::kEverySensor);
  black.step();
  EXPECT_LT(black.fieldReading(0).centre, 0.05f);
  EXPECT_GE(black.fieldReading(0).raw[1],
            1970);  // the 2000 us timeout, less up to a few sigma of noise
}

}  // namespace
}  // namespace zt::sim
