#pragma once
// Levels of detail for drawing meshes straight through a fisheye lens (GL-free, testable).
// The direct fisheye path projects each vertex through the lens in the vertex shader and lets the
// GPU draw straight edges between them, whereas the true image of a straight edge is curved. The
// error is bounded by the angle an edge subtends: for the equidistant lens the image of a straight
// line has curvature at most |sin b cos b - b| / (f b^2) ~ 0.0035 / px near the 65 deg corners of
// the 110 deg lens (b = the line's angle off axis, f = 167 px/rad), so a chord of `a` rad strays
// by f^2 a^2 x 0.0035 / 8 px from the curve: 0.12 px at a = 0.1 rad. Each mesh is therefore kept at
// several refinements (every edge at most 64 mm, 45 mm, 32 mm, ... 4 mm: steps of sqrt 2) and the
// renderer draws, per frame, the coarsest one whose edges subtend at most its angle from the
// camera (RenderOptions::lod_angle, 0.3 rad by default: ~1 px in the corners by this bound,
// measured as close to the warped reference as 0.1 rad). Refined levels are split into cubic cells
// so that cells outside the lens's cone are not drawn.
#include <cstddef>
#include <vector>

#include "core/pose.hpp"
#include "description/body_description.hpp"

namespace zt::render {

// Bisects triangles at their longest edge until no edge is longer than max_edge (m): conforming
// longest-edge bisection (Rivara). Edges are known by their end positions, so two triangles that
// share one, even through separate vertices at equal positions (flat-shaded faces), split it at
// the same midpoint and the mesh stays watertight; bisecting at the longest edge keeps thin
// triangles from splitting into ever thinner slivers. Winding, normals (renormalised mean) and
// texcoords are kept.
desc::Mesh refineMesh(const desc::Mesh& mesh, float max_edge);

// For a camera fixed to the mesh (a robot seen by its own Pixy): the mesh refined (conforming
// longest-edge bisection as refineMesh) until every triangle that can reach the camera's cone
// (`cone` rad off the camera's +z axis) has edges subtending at most `max_angle` rad, and only
// those triangles kept. Edges shorter than min_edge (m) are not split (one through the lens
// subtends 180 deg however short; such are inside the near clip anyway).
desc::Mesh refineForFixedCamera(const desc::Mesh& mesh, const Iso3& camera_from_mesh, double cone,
                                double max_angle, double min_edge);

// Longest triangle edge of a mesh (m); 0 for an empty one.
float longestEdge(const desc::Mesh& mesh);

// A piece of a mesh and the sphere holding it (mesh frame).
struct MeshChunk {
  desc::Mesh mesh;
  Vec3 centre = Vec3::Zero();  // m
  double radius = 0.0;         // m
};

// Triangles grouped by the cubic cell (edge `cell` m, mesh frame) holding their centroid, in a
// fixed order (by cell index); every triangle lands in exactly one chunk.
std::vector<MeshChunk> splitIntoCells(const desc::Mesh& mesh, float cell);

struct LodLevel {
  float max_edge = 0.0f;  // m, longest edge of any triangle of this level
  std::vector<MeshChunk> chunks;
};

inline constexpr float kLodCoarsestEdge = 0.064f;  // m, first refined level
inline constexpr float kLodFinestEdge = 0.004f;    // m, last refined level (camera >= 4 cm away)
inline constexpr float kLodCellPerEdge = 8.0f;     // cell edge of a refined level / its max edge

// A mesh at a ladder of refinements. Level 0 is the mesh unchanged (one chunk); then one level
// per rung of the sqrt-2 ladder from kLodCoarsestEdge down to kLodFinestEdge that is finer than
// the mesh's own longest edge. Levels are built on first use, each from the one before.
class LodMesh {
 public:
  LodMesh() = default;
  explicit LodMesh(const desc::Mesh& mesh);

  std::size_t levelCount() const { return edges_.size(); }
  // m, no edge of level k is longer than this (level 0: the mesh's longest edge).
  float levelEdge(std::size_t k) const { return edges_[k]; }
  // The coarsest level whose edges are at most `edge` m long (the finest when none is).
  std::size_t chooseLevel(double edge) const;
  // Built (with the levels before it) on first use. The caller may empty the chunks' meshes once
  // it has copied them (the renderer does, after uploading them).
  LodLevel& level(std::size_t k);
  bool built(std::size_t k) const { return k < levels_.size(); }
  // Distance (m) from a point to the mesh's bounds (0 inside), both in the mesh frame.
  double distanceToBounds(const Vec3& point) const;

 private:
  Vec3 box_min_ = Vec3::Zero(), box_max_ = Vec3::Zero();  // m, mesh frame
  std::vector<float> edges_;                              // m, per level
  std::vector<LodLevel> levels_;                          // built so far
  desc::Mesh refined_;                                    // the last built level, whole
};

}  // namespace zt::render
