// core/geometry: hulls, ray entries and bounding volumes on shapes whose answers are plain to see.
#include "core/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace zt {
namespace {

TEST(ConvexHull, DropsInnerAndCollinearPointsAndRunsCounterClockwise) {
  const std::vector<Vec2> pts{{1, 1}, {0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 0.5}};
  const std::vector<Vec2> hull = convexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Vec2(0, 0));  // lowest x first, then counter-clockwise
  EXPECT_EQ(hull[1], Vec2(2, 0));
  EXPECT_EQ(hull[2], Vec2(2, 2));
  EXPECT_EQ(hull[3], Vec2(0, 2));
  for (std::size_t k = 0; k < hull.size(); ++k)
    EXPECT_GT(cross(hull[k], hull[(k + 1) % 4], hull[(k + 2) % 4]), 0.0);
}

TEST(ConvexHull, OfTwoPointsIsThemSorted) {
  const std::vector<Vec2> hull = convexHull({{1, 0}, {0, 0}});
  ASSERT_EQ(hull.size(), 2u);
  EXPECT_EQ(hull[0], Vec2(0, 0));
}

TEST(HullPlanes, OfACubeAreItsSixFacesFacingOut) {
  std::vector<Vec3> cube;
  for (int c = 0; c < 8; ++c) cube.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  cube.emplace_back(0.5, 0.5, 0.5);
  const std::vector<Plane> planes = hullPlanes(cube);
  ASSERT_EQ(planes.size(), 6u);
  for (const Plane& p : planes) EXPECT_LE(p.normal.dot(Vec3(0.5, 0.5, 0.5)), p.offset);
  // Entered from x = 3 along -x at the face x = 1.
  const auto t = rayPolytopeEntry(planes, Vec3(3, 0.5, 0.5), -Vec3::UnitX(), 10.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0, 1e-12);
}

TEST(RayBoxEntry, EntersAtTheNearSlabMissesBesideAndStartsInsideAtZero) {
  const Vec3 lo(-1, -1, -1), hi(1, 1, 1);
  const auto t = rayBoxEntry(Vec3(-5, 0, 0), Vec3::UnitX(), lo, hi, 10.0);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 4.0);
  EXPECT_FALSE(rayBoxEntry(Vec3(-5, 2, 0), Vec3::UnitX(), lo, hi, 10.0));   // parallel, beside
  EXPECT_FALSE(rayBoxEntry(Vec3(-5, 0, 0), Vec3::UnitX(), lo, hi, 3.0));    // beyond max_t
  EXPECT_FALSE(rayBoxEntry(Vec3(-5, 0, 0), -Vec3::UnitX(), lo, hi, 10.0));  // pointing away
  EXPECT_EQ(rayBoxEntry(Vec3::Zero(), Vec3::UnitY(), lo, hi, 10.0), 0.0);
}

TEST(RaySphereAndCylinderEntry, MeetTheSurfaceWhereExpected) {
  const auto s = raySphereEntry(0.5, Vec3(0, 0, 3), -Vec3::UnitZ(), 10.0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(*s, 2.5);
  // Cylinder of radius 1 about (2, 0), z in [0, 1]: from the origin along +x at height 0.5.
  const auto c = rayUprightCylinderEntry(Vec3(0, 0, 0.5), Vec3::UnitX(), 2, 0, 1, 0, 1, 10.0);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(*c, 1.0);
  EXPECT_FALSE(rayUprightCylinderEntry(Vec3(0, 0, 1.5), Vec3::UnitX(), 2, 0, 1, 0, 1, 10.0));
}

TEST(RayTriangleHit, HitsInsideInFrontOnly) {
  const std::array<Vec3, 3> tri{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const auto t = rayTriangleHit(Vec3(0.25, 0.25, 2), -Vec3::UnitZ(), tri);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 2.0);
  EXPECT_FALSE(rayTriangleHit(Vec3(0.75, 0.75, 2), -Vec3::UnitZ(), tri));  // beside the edge
  EXPECT_FALSE(rayTriangleHit(Vec3(0.25, 0.25, 2), Vec3::UnitZ(), tri));   // behind
}

TEST(BoundingSphere, IsCentredOnTheBoxAndReachesTheFarthestPoint) {
  const std::vector<Vec3> pts{{0, 0, 0}, {2, 0, 0}, {0, 4, 0}};
  const Sphere s = boundingSphere(pts);
  EXPECT_EQ(s.centre, Vec3(1, 2, 0));
  EXPECT_DOUBLE_EQ(s.radius, std::sqrt(5.0));
  EXPECT_TRUE(boundsOf({}).isEmpty());
  EXPECT_EQ(boundingSphere({}).radius, 0.0);
}

}  // namespace
}  // namespace zt
