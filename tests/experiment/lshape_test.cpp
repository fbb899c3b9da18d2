// The L's interior share and stroke coverage on planted final puck positions, on the shipped L
// (worlds/fields/L/shape.yaml: a 0.5 m upright down to the corner at (0.62, 0.22), a 0.4 m foot).
#include "experiment/lshape.hpp"

#include <gtest/gtest.h>

#include "core/paths.hpp"

namespace zt::exp {
namespace {

desc::ShapeDescription shippedL() {
  return desc::loadShape(sourceRoot() / "worlds" / "fields" / "L" / "shape.yaml");
}

desc::ShapePrimitive theL() {
  return shippedL().primitives.at(0);
}

// One puck at the middle of each of the first n pieces of the L's centreline.
std::vector<Vec2> alongTheL(std::size_t n) {
  std::vector<Vec2> out;
  for (const Piece& p : centrelinePieces(theL().points))
    if (out.size() < n) out.push_back((p.from + p.to) / 2);
  return out;
}

// Ten pucks on the inner corner's diagonal, 0.08-0.26 m from the upright and 0.15-0.33 m above
// the foot: clear of the stroke (0.066 m reach), inside the L's triangle.
std::vector<Vec2> acrossTheInnerCorner() {
  std::vector<Vec2> out;
  for (int k = 0; k < 10; ++k) out.push_back({0.70 + 0.02 * k, 0.55 - 0.02 * k});
  return out;
}

TEST(LShape, TheCentrelineIsCutIntoFiveCentimetrePieces) {
  const std::vector<Piece> pieces = centrelinePieces(theL().points);
  ASSERT_EQ(pieces.size(), 18u);  // 0.5 m + 0.4 m
  EXPECT_NEAR(pieces[9].from.y(), 0.27, 1e-12);
  EXPECT_NEAR(pieces[10].from.x(), 0.62, 1e-12);  // the foot starts at the corner
  EXPECT_NEAR(pieces[10].to.x(), 0.67, 1e-12);
}

TEST(LShape, PucksAlongTheWholeLCoverItAndLeaveNoInterior) {
  const std::vector<Vec2> along = alongTheL(18);
  EXPECT_EQ(strokeCoverage(along, theL()), 1.0);
  EXPECT_EQ(interiorShare(along, theL()), 0.0);
}

TEST(LShape, PucksOnTheFootBeyondTheCornerBuildOnlyItsPieces) {
  std::vector<Vec2> foot;
  for (int k = 0; k < 7; ++k) foot.push_back({0.695 + 0.05 * k, 0.22});  // piece midpoints
  EXPECT_NEAR(*strokeCoverage(foot, theL()), 7.0 / 18.0, 1e-12);
}

TEST(LShape, PucksPiledAcrossTheInnerCornerAreAllInterior) {
  EXPECT_EQ(interiorShare(acrossTheInnerCorner(), theL()), 1.0);
  EXPECT_EQ(strokeCoverage(acrossTheInnerCorner(), theL()), 0.0);
  std::vector<Vec2> half = alongTheL(10);
  for (const Vec2& p : acrossTheInnerCorner()) half.push_back(p);
  EXPECT_EQ(interiorShare(half, theL()), 0.5);
}

TEST(LShape, PucksBeyondTheArmsOrOnTheStrokesEdgeAreNotInterior) {
  EXPECT_EQ(interiorShare({{0.3, 0.5}, {1.3, 0.6}, {0.8, 0.1}}, theL()), 0.0);
  // Inside the triangle, 0.06 m from the upright: within 0.1007 / 2 + 0.016 m of it.
  EXPECT_EQ(interiorShare({{0.68, 0.5}}, theL()), 0.0);
  EXPECT_EQ(interiorShare({{0.69, 0.5}}, theL()), 1.0);  // 0.07 m: off the stroke
}

TEST(LShape, AShapeWithoutExactlyOnePolylineHasNoMeasures) {
  const std::vector<Vec2> pucks = alongTheL(18);
  EXPECT_FALSE(measureLShape(std::nullopt, pucks).stroke_coverage);
  desc::ShapeDescription segment = shippedL();
  segment.primitives[0].type = desc::ShapeType::Segment;
  EXPECT_FALSE(measureLShape(segment, pucks).stroke_coverage);
  desc::ShapeDescription two = shippedL();
  two.primitives.push_back(two.primitives[0]);
  EXPECT_FALSE(measureLShape(two, pucks).interior_share);
  const LShapeMeasures l = measureLShape(shippedL(), pucks);
  EXPECT_EQ(l.interior_share, 0.0);
  EXPECT_EQ(l.stroke_coverage, 1.0);
}

TEST(LShape, APolylineOfOtherThanThreePointsIsCoveredButHasNoInterior) {
  desc::ShapePrimitive u = theL();
  u.points.push_back({1.02, 0.72});  // a U: no single triangle is its concavity
  EXPECT_FALSE(interiorShare(acrossTheInnerCorner(), u));
  EXPECT_EQ(centrelinePieces(u.points).size(), 28u);
  // The L's 18 pieces, and the new arm's first: the foot's last puck lies 0.025 m beside it.
  EXPECT_NEAR(*strokeCoverage(alongTheL(18), u), 19.0 / 28.0, 1e-12);
  EXPECT_FALSE(interiorShare({}, theL())) << "no pucks, no share";
}

}  // namespace
}  // namespace zt::exp
