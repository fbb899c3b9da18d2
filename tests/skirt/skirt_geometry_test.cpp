#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "skirt/obj.hpp"
#include "skirt/skirt.hpp"

namespace zt::skirt {
namespace {

constexpr double kTol = 1e-4;  // m, the 0.1 mm
constexpr double kDeg = std::numbers::pi / 180.0;

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Angle at corner c between the outline's edges to its neighbours.
double cornerAngle(const Outline& o, std::size_t c) {
  const std::size_t n = o.points.size();
  const Vec2 a = (o.points[(c + n - 1) % n] - o.points[c]).normalized();
  const Vec2 b = (o.points[(c + 1) % n] - o.points[c]).normalized();
  return std::acos(a.dot(b));
}

TEST(SkirtOutline, DefaultHasTheApexTangentPointsAndRadiusOfTheParameters) {
  const SkirtGeometry g = buildSkirt(SkirtDef{});
  const double r = 0.069, big_l = 0.119;
  ASSERT_FALSE(g.outline.points.empty());
  EXPECT_NEAR(g.outline.points[0].x(), big_l, kTol);
  EXPECT_NEAR(g.outline.points[0].y(), 0.0, kTol);
  ASSERT_EQ(g.tangent_points.size(), 2u);
  const double xt = r * r / big_l, yt = r * std::sqrt(big_l * big_l - r * r) / big_l;
  EXPECT_NEAR(g.tangent_points[0].x(), xt, kTol);
  EXPECT_NEAR(g.tangent_points[0].y(), yt, kTol);
  EXPECT_NEAR(g.tangent_points[1].x(), xt, kTol);
  EXPECT_NEAR(g.tangent_points[1].y(), -yt, kTol);
  for (std::size_t i = 1; i < g.outline.points.size(); ++i) {
    EXPECT_TRUE(g.outline.on_arc[i]);
    EXPECT_NEAR(g.outline.points[i].norm(), r, kTol) << i;
  }
  // Tangency: each side from the apex is perpendicular to the radius at its tangent point.
  const Vec2 apex = g.outline.points[0];
  for (const Vec2& t : g.tangent_points)
    EXPECT_NEAR((apex - t).normalized().dot(t.normalized()), 0.0, 1e-9);
  EXPECT_NEAR(cornerAngle(g.outline, 0), 2.0 * std::asin(r / big_l), 1e-9);  // 71 deg
  EXPECT_EQ(g.outline.points.size(), 66u);  // apex + 65 arc points, as models/generate.py
}

TEST(SkirtOutline, WideWedgeHasTheGivenApexAngle) {
  for (double half : {25.0, 45.0}) {
    SkirtDef d;
    d.style = WedgeStyle::Wide;
    d.apex_half_angle = half * kDeg;
    const SkirtGeometry g = buildSkirt(d);
    EXPECT_NEAR(g.outline.points[0].x(), d.radius / std::sin(half * kDeg), kTol);
    EXPECT_NEAR(cornerAngle(g.outline, 0), 2.0 * half * kDeg, 1e-9) << half;
  }
}

TEST(SkirtOutline, BluntNoseIsAFlatOfTheGivenWidthOnTheTangentSides) {
  SkirtDef d;
  d.style = WedgeStyle::Blunt;
  d.nose_width = 0.02;
  const SkirtGeometry g = buildSkirt(d);
  ASSERT_EQ(g.corners.size(), 2u);
  EXPECT_NEAR((g.corners[1] - g.corners[0]).norm(), 0.02, kTol);
  EXPECT_NEAR(g.corners[0].x(), g.corners[1].x(), 1e-12);
  // The corners lie on the default wedge's sides: same tangent points as the pointed wedge.
  const SkirtGeometry pointed = buildSkirt(SkirtDef{});
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR((g.tangent_points[i] - pointed.tangent_points[i]).norm(), 0.0, kTol);
}

TEST(SkirtOutline, PloughBladeIsStraightAcrossTheFront) {
  SkirtDef d;
  d.style = WedgeStyle::Plough;
  const SkirtGeometry g = buildSkirt(d);
  ASSERT_EQ(g.corners.size(), 2u);
  EXPECT_NEAR(g.corners[0].x(), d.blade_distance, kTol);
  EXPECT_NEAR(g.corners[1].y() - g.corners[0].y(), d.blade_width, kTol);
  for (const Vec2& t : g.tangent_points) EXPECT_NEAR(t.norm(), d.radius, kTol);
}

TEST(SkirtOutline, AsymmetricApexSitsAtItsOffsetWithBothSidesTangent) {
  SkirtDef d;
  d.style = WedgeStyle::Asymmetric;
  d.apex_offset = 0.025;
  const SkirtGeometry g = buildSkirt(d);
  EXPECT_NEAR(g.outline.points[0].y(), 0.025, kTol);
  for (const Vec2& t : g.tangent_points)
    EXPECT_NEAR((g.outline.points[0] - t).normalized().dot(t.normalized()), 0.0, 1e-9);
}

TEST(SkirtOutline, EveryStyleIsConvexAndCounterClockwise) {
  for (int s = 0; s < static_cast<int>(styleNames().size()); ++s) {
    SkirtDef d;
    d.style = static_cast<WedgeStyle>(s);
    const SkirtGeometry g = buildSkirt(d);
    const auto& p = g.outline.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 e0 = p[(i + 1) % p.size()] - p[i],
                 e1 = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
      EXPECT_GE(cross(e0, e1), -1e-12) << styleNames()[static_cast<std::size_t>(s)] << " at " << i;
    }
  }
}

// Circle plus pieces is the outline: every point of a grid is inside one iff inside the other
// (up to the chords of the arc sampling, 64 segments: < 0.1 mm sagitta).
TEST(SkirtCollision, CirclePlusConvexPiecesCoverExactlyTheOutline) {
  for (int s = 0; s < static_cast<int>(styleNames().size()); ++s) {
    SkirtDef d;
    d.style = static_cast<WedgeStyle>(s);
    const SkirtGeometry g = buildSkirt(d);
    for (const Prism& piece : g.pieces) {
      EXPECT_NEAR(piece.z0, d.clearance, 1e-12);
      EXPECT_NEAR(piece.z1, d.clearance + d.height, 1e-12);
      const Outline poly{piece.polygon, std::vector<bool>(piece.polygon.size(), false)};
      for (std::size_t i = 0; i < piece.polygon.size(); ++i) {  // convex, CCW
        const auto& q = piece.polygon;
        EXPECT_GE(
            cross(q[(i + 1) % q.size()] - q[i], q[(i + 2) % q.size()] - q[(i + 1) % q.size()]),
            -1e-12);
      }
    }
    int mismatches = 0;
    for (double x = -0.2; x <= 0.2; x += 0.0025) {
      for (double y = -0.2; y <= 0.2; y += 0.0025) {
        const Vec2 p(x, y);
        bool in_union = p.norm() < d.radius;
        for (const Prism& piece : g.pieces)
          in_union = in_union ||
                     insideOutline({piece.polygon, std::vector<bool>(piece.polygon.size())}, p);
        const double dist = signedDistance(g.outline, p);
        if (std::abs(dist) > 1e-4 && in_union != (dist < 0)) ++mismatches;
      }
    }
    EXPECT_EQ(mismatches, 0) << styleNames()[static_cast<std::size_t>(s)];
  }
}

TEST(SkirtMesh, BandIsClosedWithOutwardNormals) {
  const SkirtGeometry g = buildSkirt(SkirtDef{});
  const TriMesh m = bandMesh(g);
  std::map<std::tuple<long, long, long, long, long, long>, int> edges;
  const auto key = [](const Vec3& p) {
    return std::make_tuple(std::lround(p.x() * 1e7), std::lround(p.y() * 1e7),
                           std::lround(p.z() * 1e7));
  };
  double volume = 0.0;
  for (const auto& t : m.triangles) {
    Vec3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = m.positions[static_cast<std::size_t>(t[static_cast<std::size_t>(k)].position)];
    const Vec3 geometric = (v[1] - v[0]).cross(v[2] - v[0]);
    EXPECT_GT(geometric.dot(m.normals[static_cast<std::size_t>(t[0].normal)]), 0.0);
    volume += v[0].dot(v[1].cross(v[2])) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const auto a = key(v[k]), b = key(v[(k + 1) % 3]);
      ++edges[std::tuple_cat(a, b)];
    }
  }
  for (const auto& [e, count] : edges) {
    const auto reverse = std::make_tuple(std::get<3>(e), std::get<4>(e), std::get<5>(e),
                                         std::get<0>(e), std::get<1>(e), std::get<2>(e));
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count(reverse), 1u);
  }
  // Volume ~ perimeter x thickness x height (0.5 m x 5 mm x 25 mm ~ 62 cm^3).
  EXPECT_GT(volume, 4e-5);
  EXPECT_LT(volume, 8e-5);
}

TEST(SkirtObj, HeaderStatesTheParametersAndFacesReferToVertices) {
  const SkirtGeometry g = buildSkirt(SkirtDef{});
  const std::string text = objText(prismMesh(g.pieces.at(0)), parameterLines(g.def));
  EXPECT_NE(text.find("# radius 0.069 m"), std::string::npos);
  EXPECT_NE(text.find("# apex_distance 0.119 m"), std::string::npos);
  EXPECT_NE(text.find("v 0.119000 0.000000 0.002000"), std::string::npos);
  EXPECT_NE(text.find("f 1//1 "), std::string::npos);
}

TEST(SkirtProblems, BadParametersNameTheirField) {
  const auto field = [](const SkirtDef& d) {
    return problems(d).empty() ? "" : problems(d).front().field;
  };
  SkirtDef d;
  EXPECT_TRUE(problems(d).empty());
  d.radius = -0.01;
  EXPECT_EQ(field(d), "radius");
  d = {};
  d.radius = 0.0;
  EXPECT_EQ(field(d), "radius");
  d = {};
  d.apex_distance = 0.05;  // inside the 69 mm circle
  EXPECT_EQ(field(d), "apex_distance");
  d = {};
  d.clearance = 0.03;  // above the 25 mm band
  EXPECT_EQ(field(d), "clearance");
  d = {};
  d.style = WedgeStyle::Blunt;
  d.nose_width = 0.2;
  EXPECT_EQ(field(d), "nose_width");
  d = {};
  d.style = WedgeStyle::Wide;
  d.apex_half_angle = 2.0;
  EXPECT_EQ(field(d), "apex_half_angle");
  d = {};
  d.style = WedgeStyle::None;
  d.apex_distance = 0.01;  // irrelevant without a wedge
  EXPECT_TRUE(problems(d).empty());
  EXPECT_THROW(buildSkirt(SkirtDef{.radius = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace zt::skirt
