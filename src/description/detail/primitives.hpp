#pragma once
// Private to description/: URDF primitives tessellated into triangle meshes for visuals, centred on
// the shape frame, counter-clockwise seen from outside, flat normals on flat faces.
#include "description/body_description.hpp"

namespace zt::desc::detail {

inline constexpr int kCylinderSegments = 32;
inline constexpr int kSphereStacks = 16;
inline constexpr int kSphereSlices = 32;

// 24 vertices, 12 triangles. Every face has uv 0..1; on the top (+z) face u runs along +x and v
// along +y, so an image laid on a screen box has (0, 0) at the box's -x, -y corner.
Mesh boxMesh(const Vec3& size);
// Axis along z; side (smooth normals) plus two flat caps: 4 * kCylinderSegments triangles.
Mesh cylinderMesh(double radius, double length);
// UV sphere: kSphereSlices * (2 * kSphereStacks - 2) triangles.
Mesh sphereMesh(double radius);

}  // namespace zt::desc::detail
