#pragma once
// One rigid body as read from a URDF: every link joined by fixed joints is merged into the root
// link's frame ("body frame"). Plain data, validated once at load, never changed afterwards.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace zt::desc {

enum class ShapeKind { Box, Sphere, Cylinder, ConvexHull };

struct CollisionShape {
  std::string link;  // URDF link the shape came from (e.g. "left_track")
  ShapeKind kind = ShapeKind::Box;
  Vec3 box_size = Vec3::Zero();   // m, full extents (Box)
  double radius = 0.0;            // m (Sphere, Cylinder)
  double length = 0.0;            // m, along the shape's local z (Cylinder)
  std::vector<Vec3> hull_points;  // m, in the shape's local frame, scale applied (ConvexHull)
  Iso3 pose = Iso3::Identity();   // shape frame in the body frame
};

struct Mesh {
  std::vector<float> positions;        // m, xyz per vertex, in the mesh file's frame, scale applied
  std::vector<float> normals;          // unit, xyz per vertex
  std::vector<float> texcoords;        // uv per vertex, empty when the file has none
  std::vector<std::uint32_t> indices;  // triangles
};

struct Visual {
  std::string link;
  std::string mesh_file;                              // resolved path ("" for a primitive)
  Mesh mesh;                                          // primitives are tessellated into meshes too
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};  // linear 0..1, from the URDF material
  std::string material;                               // URDF material name
  Iso3 pose = Iso3::Identity();                       // visual frame in the body frame
};

struct Frame {
  std::string name;              // URDF link name (sensor frames are links without geometry)
  Iso3 pose = Iso3::Identity();  // link frame in the body frame
};

struct BodyDescription {
  std::string source_file;                            // the URDF path, for error messages
  std::string name;                                   // <robot name="...">
  double mass = 0.0;                                  // kg; 0 = static body
  Vec3 com = Vec3::Zero();                            // m, centre of mass in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the COM, body-frame axes
  std::vector<CollisionShape> shapes;
  std::vector<Visual> visuals;
  std::vector<Frame> frames;  // every link, root included (identity)

  const Frame* findFrame(const std::string& link_name) const;
};

}  // namespace zt::desc
