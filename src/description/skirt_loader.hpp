#pragma once
// SKIRT.yaml (yaml-cpp) -> skirt::SkirtDef, and a skirt applied to a robot: in memory (the robot
// body's skirt-link shapes and visuals replaced) or as URDF text (the stock URDF with its skirt
// link rewritten, for `zumotwin skirt`). Mass properties stay the URDF's: the foam band is a few
// grams (0.3 kg/m^2 x 0.5 m x 25 mm ~ 4 g, docs/hardware.md §14) and the URDF's skirt link lumps it
// with the acrylic plate.
//
// SKIRT.yaml is a flat map of the SkirtDef fields (skirt/skirt.hpp), SI units:
//   name: apex90            # [A-Za-z0-9_-]; default: the file's stem
//   style: wide             # tangent | blunt | wide | asymmetric | plough | none
//   apex_half_angle: 0.7853981634
// Keys left out take SkirtDef's defaults (urdf/zumo32u4.urdf's skirt).
#include <filesystem>
#include <string>
#include <vector>

#include "description/body_description.hpp"
#include "skirt/skirt.hpp"

namespace zt::desc {

// Throws InputError(file, key, expected) for an unreadable file, an unknown key, a wrong type or a
// skirt that cannot be built (skirt::problems).
skirt::SkirtDef loadSkirtFile(const std::filesystem::path& file);

// Every SKIRT.yaml key with its unit and meaning, in file order (documentation and `--help`).
struct SkirtKeyInfo {
  std::string key;
  std::string unit;
  std::string meaning;
};
const std::vector<SkirtKeyInfo>& skirtKeys();

// The robot with the skirt link's collision shapes and visuals replaced by the skirt's (a cylinder
// plus the convex front pieces; band and plate meshes), placed in the skirt link's frame.
BodyDescription withSkirt(const BodyDescription& robot, const skirt::SkirtGeometry& skirt);

// Highest point of a body's collision shapes (m, body frame): the puck height for the clearance
// check.
double collisionTop(const BodyDescription& body);

// File names `zumotwin skirt` writes beside the URDF.
struct SkirtFiles {
  std::string band = "skirt.obj";
  std::string plate = "skirt_plate.obj";
  std::vector<std::string> pieces;  // skirt_collision_<k>.obj
};

// The stock URDF's text with its <link name="skirt"> block replaced by the skirt (meshes named by
// `files`, relative to the new URDF) and every other relative mesh path rewritten so it resolves
// from anywhere (package://zumotwin/... inside the project, absolute otherwise). Throws InputError
// when the URDF has no skirt link.
std::string skirtUrdfText(const std::filesystem::path& stock_urdf,
                          const skirt::SkirtGeometry& skirt, const SkirtFiles& files,
                          const std::string& skirt_file);

}  // namespace zt::desc
