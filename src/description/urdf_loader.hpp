#pragma once
// URDF (urdfdom) + meshes (assimp) -> BodyDescription. Links joined by fixed joints are merged into
// the root link's frame; any other joint type is an input error. Mass and inertia are the URDF's
// <inertial> values combined with the parallel-axis theorem, never recomputed from shapes.
#include <filesystem>

#include "description/body_description.hpp"

namespace zt::desc {

// What the loader checks beyond a well-formed URDF, per role:
//  Robot: links left_track and right_track, each with >= 2 sphere collisions; links skirt, pixy,
//         pixy_optical, marker, proximity_front, line_sensor_dn1..line_sensor_dn5; mass > 0.
//  Puck:  mass > 0 and >= 1 collision.
//  Arena: mass == 0 (static); a link "screen" with one box collision whose top face is z = 0 and
//         whose footprint is [0, W] x [0, H] in the root frame.
enum class BodyRole { Robot, Puck, Arena };

// Throws zt::InputError("<urdf or mesh path>", "<link/element>", "<what was expected>").
BodyDescription loadBody(const std::filesystem::path& urdf_path, BodyRole role);

// Loads one mesh file (OBJ/STL/DAE) with assimp, triangulated, scale applied; throws InputError.
Mesh loadMesh(const std::filesystem::path& mesh_path, const Vec3& scale);

}  // namespace zt::desc
