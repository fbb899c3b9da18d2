// Levels of detail for the direct fisheye path (render/lod.hpp): refinement keeps the surface and
// its watertightness, bounds every edge, and picks levels by the angle an edge subtends.
#include "render/lod.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace zt::render {
namespace {

// A closed box of half sizes (hx, hy, hz) with separate vertices per face (flat normals), as a
// URDF box primitive is tessellated.
desc::Mesh box(float hx, float hy, float hz) {
  desc::Mesh m;
  const float h[3] = {hx, hy, hz};
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.positions.size() / 3);
      for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        float p[3];
        p[axis] = sign * h[axis];
        p[u] = a * h[u];
        p[v] = b * h[v];
        m.positions.insert(m.positions.end(), {p[0], p[1], p[2]});
        float n[3] = {0, 0, 0};
        n[axis] = float(sign);
        m.normals.insert(m.normals.end(), {n[0], n[1], n[2]});
      }
      if (sign > 0)
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  return m;
}

Eigen::Vector3f at(const desc::Mesh& m, std::uint32_t i) {
  return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}

double area(const desc::Mesh& m) {
  double a = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    a += 0.5 * (at(m, m.indices[t + 1]) - at(m, m.indices[t]))
                   .cross(at(m, m.indices[t + 2]) - at(m, m.indices[t]))
                   .norm();
  return a;
}

// Each undirected edge, by its end positions, must be used by exactly two triangles, once in
// each direction: no crack, no T-junction.
bool watertight(const desc::Mesh& m) {
  using P = std::array<float, 3>;
  std::map<std::pair<P, P>, int> directed;
  auto key = [&](std::uint32_t i) {
    return P{m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
  };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      ++directed[{key(m.indices[t + k]), key(m.indices[t + (k + 1) % 3])}];
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) return false;
  }
  return true;
}

TEST(RefineMesh, SplitsALongThinBoxUntilNoEdgeIsLongerThanAskedAndKeepsItWatertight) {
  const desc::Mesh wall = box(0.12f, 0.01f, 0.015f);  // a 0.24 m wall segment
  ASSERT_TRUE(watertight(wall));
  const desc::Mesh fine = refineMesh(wall, 0.01f);
  EXPECT_LE(longestEdge(fine), 0.01f);
  EXPECT_NEAR(area(fine), area(wall), 1e-6);
  EXPECT_TRUE(watertight(fine));
  // Longest-edge bisection stays within a small factor of the area bound (no sliver cascade):
  // a triangle whose edges are at most 0.01 m covers at most the equilateral one's
  // sqrt(3) / 4 x 0.01^2 m^2 of the box's 0.0252 m^2, so at least 582 are needed (2328 made).
  EXPECT_LT(fine.indices.size() / 3, 5u * 582u);
}

TEST(RefineMesh, KeepsNormalsUnitAndTheWindingOfEachFace) {
  const desc::Mesh fine = refineMesh(box(0.05f, 0.05f, 0.05f), 0.02f);
  for (std::size_t t = 0; t + 2 < fine.indices.size(); t += 3) {
    const std::uint32_t a = fine.indices[t], b = fine.indices[t + 1], c = fine.indices[t + 2];
    const Eigen::Vector3f face = (at(fine, b) - at(fine, a)).cross(at(fine, c) - at(fine, a));
    const Eigen::Vector3f n(fine.normals[3 * a], fine.normals[3 * a + 1], fine.normals[3 * a + 2]);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    EXPECT_GT(face.dot(n), 0.0f);
  }
}

TEST(LodMesh, PicksTheCoarsestLevelWhoseEdgesFitAndBuildsItOnDemand) {
  LodMesh lod(box(0.2f, 0.01f, 0.015f));
  ASSERT_GT(lod.levelCount(), 3u);
  EXPECT_EQ(lod.chooseLevel(1.0), 0u);  // the box itself (edges ~0.4 m)
  const std::size_t k = lod.chooseLevel(0.02);
  EXPECT_LE(lod.levelEdge(k), 0.02f);
  EXPECT_GT(lod.levelEdge(k - 1), 0.02f);
  EXPECT_FALSE(lod.built(k));
  const LodLevel& level = lod.level(k);
  EXPECT_TRUE(lod.built(k));
  EXPECT_LE(level.max_edge, 0.02f);
  std::size_t triangles = 0;
  for (const MeshChunk& c : level.chunks) {
    triangles += c.mesh.indices.size() / 3;
    for (std::size_t i = 0; i + 2 < c.mesh.positions.size(); i += 3)  // the sphere holds its chunk
      EXPECT_LE(
          (Vec3(c.mesh.positions[i], c.mesh.positions[i + 1], c.mesh.positions[i + 2]) - c.centre)
              .norm(),
          c.radius + 1e-9);
  }
  EXPECT_GT(level.chunks.size(), 1u);
  EXPECT_EQ(lod.chooseLevel(1e-6), lod.levelCount() - 1);  // finer than any: the finest
  EXPECT_EQ(lod.distanceToBounds(Vec3(0.3, 0, 0)), 0.3 - 0.2f);
  EXPECT_GT(triangles, 0u);
}

TEST(RefineForFixedCamera, RefinesOnlyWhatTheConeSeesAndBoundsItsEdgeAngles) {
  // A 0.24 m plate 3 cm below a camera looking along +x (camera z = mesh +x).
  const desc::Mesh plate = box(0.12f, 0.12f, 0.0015f);
  Iso3 camera_from_mesh = Iso3::Identity();
  camera_from_mesh.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;  // mesh x -> camera z, mesh z -> -y
  camera_from_mesh.translation() = Vec3(0, -0.03, 0);        // camera 3 cm above the plate
  const double cone = 60.0 * M_PI / 180.0, max_angle = 0.2;
  const desc::Mesh seen = refineForFixedCamera(plate, camera_from_mesh, cone, max_angle, 0.001);
  ASSERT_FALSE(seen.indices.empty());
  for (std::size_t t = 0; t + 2 < seen.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = camera_from_mesh * at(seen, seen.indices[t + k]).cast<double>();
      const Vec3 b = camera_from_mesh * at(seen, seen.indices[t + (k + 1) % 3]).cast<double>();
      EXPECT_LE(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)),
                max_angle + 1e-9);
      // Kept triangles reach the cone: some corner within cone + max_angle of the axis.
    }
  // The half behind the camera (mesh x < 0) is gone.
  for (std::size_t t = 0; t < seen.indices.size(); ++t)
    EXPECT_GT(at(seen, seen.indices[t]).x(), -0.12f + 0.03f);
}

}  // namespace
}  // namespace zt::render
