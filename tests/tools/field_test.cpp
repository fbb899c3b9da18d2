// The field generator: 0 in the goal region, f = 1 - d/d_max outside (field.hpp), each primitive's
// distance at hand-computed points.
#include "tools/field.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace zt::tools {
namespace {

using desc::ShapeDescription;
using desc::ShapePrimitive;
using desc::ShapeType;

// A 1.0 x 0.5 m arena at 10 x 5 px: pixel centres at x = 0.05, 0.15, ..., 0.95 and, from the top
// row down, y = 0.45, 0.35, 0.25, 0.15, 0.05.
ShapeDescription tenByFive(std::vector<ShapePrimitive> primitives) {
  ShapeDescription s;
  s.arena_width = 1.0;
  s.arena_height = 0.5;
  s.width_px = 10;
  s.height_px = 5;
  s.exponent = 1.0;  // f = 1 - d/d_max: easy numbers by hand
  s.primitives = std::move(primitives);
  return s;
}

ShapePrimitive segment(double x0, double y0, double x1, double y1, double width) {
  return ShapePrimitive{ShapeType::Segment, {{x0, y0}, {x1, y1}}, width, 0.0};
}

int grey(const ImageRgba8& image, int x, int y) {
  return image.at(x, y).r;
}

TEST(Field, SegmentFieldIsZeroInTheGoalAndOneMinusDOverDmaxOutside) {
  // Segment y = 0.25 from x 0.3 to 0.7, 0.08 m wide: pixel centres x 0.35..0.65 of row 2 are in it.
  const FieldImages f = generateField(tenByFive({segment(0.3, 0.25, 0.7, 0.25, 0.08)}));
  ASSERT_EQ(f.field.width, 10);
  ASSERT_EQ(f.field.height, 5);
  for (int col = 3; col <= 6; ++col) {
    EXPECT_EQ(grey(f.field, col, 2), 0) << col;
    EXPECT_EQ(grey(f.eval, col, 2), 0) << col;
  }
  EXPECT_EQ(f.goal_pixels, 4);
  // d_max: a corner pixel (0.05, 0.45) to the end (0.3, 0.25): hypot(0.25, 0.2) - 0.04 = 0.28016 m.
  EXPECT_NEAR(f.d_max, std::hypot(0.25, 0.2) - 0.04, 1e-12);
  // (0.25, 0.25): 0.05 from the end, 0.01 from the goal: 255 (1 - 0.01 / 0.28016) = 245.9 -> 246.
  EXPECT_EQ(grey(f.field, 2, 2), 246);
  EXPECT_EQ(grey(f.eval, 2, 2), 255);
  // (0.05, 0.25): 0.21 from the goal: 255 (1 - 0.21 / 0.28016) = 63.86 -> 64.
  EXPECT_EQ(grey(f.field, 0, 2), 64);
  // The farthest pixel keeps grey 1: 0 marks the goal only.
  EXPECT_EQ(grey(f.field, 0, 0), 1);
  EXPECT_EQ(grey(f.field, 9, 4), 1);
}

TEST(Field, TheExponentBendsTheFallOff) {
  EXPECT_DOUBLE_EQ(fieldValue(0.0, 1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(fieldValue(0.5, 1.0, 3.0), 0.875);  // 1 - 0.5^3
  EXPECT_DOUBLE_EQ(fieldValue(0.5, 1.0, 1.0), 0.5);
  EXPECT_EQ(fieldGrey(0.5, 1.0, 3.0), 223);  // 255 x 0.875 = 223.1
  ShapeDescription s = tenByFive({segment(0.3, 0.25, 0.7, 0.25, 0.08)});
  s.exponent = 3.0;
  // (0.05, 0.25): d / d_max = 0.21 / 0.28016: 255 (1 - 0.7496^3) = 147.6 -> 148.
  EXPECT_EQ(grey(generateField(s).field, 0, 2), 148);
}

TEST(Field, AResponseStoresTheGreyWhoseReadingIsTheFieldValue) {
  GreyResponse square{};  // a sensor reading (grey / 255)^2
  for (int g = 0; g < 256; ++g) square[static_cast<std::size_t>(g)] = (g / 255.0) * (g / 255.0);
  EXPECT_EQ(greyForReading(0.25, square), 127);  // 127 reads 0.24804, 128 reads 0.25196
  EXPECT_EQ(greyForReading(1.0, square), 255);
  EXPECT_EQ(greyForReading(0.0, square), 1);  // never 0 outside the goal
  const FieldImages f = generateField(tenByFive({segment(0.3, 0.25, 0.7, 0.25, 0.08)}), &square);
  // (0.05, 0.25): f = 1 - 0.21 / 0.28016 = 0.2504 -> grey 127.6 -> 128.
  EXPECT_EQ(grey(f.field, 0, 2), 128);
  EXPECT_EQ(grey(f.field, 4, 2), 0);
}

TEST(Field, OnlyGoalPixelsAreBlackAndTheEvalMaskMatchesThem) {
  const FieldImages f = generateField(tenByFive({segment(0.1, 0.1, 0.9, 0.4, 0.05)}));
  int black = 0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 10; ++x) {
      EXPECT_EQ(grey(f.field, x, y) == 0, grey(f.eval, x, y) == 0) << x << "," << y;
      EXPECT_TRUE(grey(f.eval, x, y) == 0 || grey(f.eval, x, y) == 255);
      black += grey(f.field, x, y) == 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(black, f.goal_pixels);
  EXPECT_GT(black, 0);
}

TEST(Field, GreyFallsWithDistanceAndRoundsToEightBits) {
  EXPECT_EQ(fieldGrey(0.0, 1.0), 0);
  EXPECT_EQ(fieldGrey(1e-9, 1.0), 255);
  EXPECT_EQ(fieldGrey(0.5, 1.0), 128);  // 127.5 rounds up
  EXPECT_EQ(fieldGrey(0.25, 1.0), 191);
  EXPECT_EQ(fieldGrey(1.0, 1.0), 1);
}

TEST(Field, SegmentDistanceIsToTheStrokeEdgeWithRoundEnds) {
  const ShapePrimitive s = segment(0.0, 0.0, 1.0, 0.0, 0.2);
  EXPECT_DOUBLE_EQ(distanceToPrimitive(s, 0.5, 0.05), 0.0);
  EXPECT_NEAR(distanceToPrimitive(s, 0.5, 0.4), 0.3, 1e-12);
  EXPECT_NEAR(distanceToPrimitive(s, 1.5, 0.0), 0.4, 1e-12);   // beyond the end: round cap
  EXPECT_NEAR(distanceToPrimitive(s, -0.3, 0.4), 0.4, 1e-12);  // 0.5 from (0, 0), less 0.1
}

TEST(Field, PolylineDistanceIsToItsNearestSegment) {
  // An 'L': down from (0, 1) to (0, 0), then right to (1, 0), 0.1 m wide.
  const ShapePrimitive l{ShapeType::Polyline, {{0, 1}, {0, 0}, {1, 0}}, 0.1, 0.0};
  EXPECT_DOUBLE_EQ(distanceToPrimitive(l, 0.02, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(distanceToPrimitive(l, 0.5, -0.04), 0.0);
  EXPECT_NEAR(distanceToPrimitive(l, 0.5, 0.3), 0.25, 1e-12);  // 0.3 above the foot
  EXPECT_NEAR(distanceToPrimitive(l, 0.6, 0.8), 0.55, 1e-12);  // 0.6 from the upright
}

TEST(Field, PolygonIsFilledAndDistanceOutsideIsToItsEdge) {
  const ShapePrimitive square{ShapeType::Polygon, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(distanceToPrimitive(square, 0.5, 0.5), 0.0);  // the middle, far from edges
  EXPECT_DOUBLE_EQ(distanceToPrimitive(square, 0.9, 0.1), 0.0);
  EXPECT_NEAR(distanceToPrimitive(square, 1.3, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(distanceToPrimitive(square, 1.3, 1.4), 0.5, 1e-12);  // to the corner (1, 1)
}

TEST(Field, CircleIsARingOfItsWidth) {
  const ShapePrimitive ring{ShapeType::Circle, {{0, 0}}, 0.1, 0.5};
  EXPECT_DOUBLE_EQ(distanceToPrimitive(ring, 0.52, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(distanceToPrimitive(ring, 0.0, -0.47), 0.0);
  EXPECT_NEAR(distanceToPrimitive(ring, 0.0, 0.0), 0.45, 1e-12);  // the centre is not goal
  EXPECT_NEAR(distanceToPrimitive(ring, 0.6, 0.8), 0.45, 1e-12);  // 1.0 from the centre
}

TEST(Field, TheGoalIsTheUnionOfItsPrimitives) {
  ShapeDescription s = tenByFive({segment(0.0, 0.0, 0.2, 0.0, 0.02),
                                  ShapePrimitive{ShapeType::Circle, {{0.8, 0.25}}, 0.02, 0.1}});
  EXPECT_DOUBLE_EQ(distanceToGoal(s, 0.1, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(distanceToGoal(s, 0.9, 0.25), 0.0);
  EXPECT_NEAR(distanceToGoal(s, 0.4, 0.0), 0.19, 1e-12);  // the segment's end (0.2, 0) is nearer
  EXPECT_NEAR(distanceToGoal(s, 0.5, 0.0), std::hypot(0.3, 0.25) - 0.11, 1e-12);  // the ring
}

}  // namespace
}  // namespace zt::tools
