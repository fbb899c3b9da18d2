#pragma once
// A parametric foam-board skirt: a circle around the robot plus an optional front shape (pointed
// wedge, blunt nose, plough blade), as the convex hull of the circle and a few corner points.
// Pure geometry in the robot frame (x forward, y left, z up, origin on the floor under the centre),
// SI units. No file formats here except the plain-text OBJ writer (obj.hpp).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace zt::skirt {

using Vec2 = Eigen::Vector2d;

enum class WedgeStyle {
  Tangent,     // apex at apex_distance, sides tangent to the circle (the authors' design)
  Blunt,       // the tangent wedge with its apex cut off by a flat nose of nose_width
  Wide,        // a tangent wedge given by its apex half-angle (apex at radius / sin(half-angle))
  Asymmetric,  // apex at (apex_distance, apex_offset): the two sides tangent, of different length
  Plough,  // a straight front blade of blade_width at blade_distance, ends tangent to the circle
  None,    // the circle alone
};

// Defaults are urdf/zumo32u4.urdf's skirt (models/generate.py), sources in docs/hardware.md.
struct SkirtDef {
  std::string name = "default";  // names the generated URDF (zumo32u4_<name>.urdf)
  double radius = 0.069;         // m, circle radius r; docs/hardware.md §14 (L), §15
  WedgeStyle style = WedgeStyle::Tangent;
  double apex_distance = 0.119;        // m, apex ahead of centre; docs/hardware.md §14, §15 (L)
  double apex_offset = 0.0;            // m, asymmetric: apex to the left (+) or right (-) of x
  double apex_half_angle = 0.6200566;  // rad, wide: half the apex angle; default asin(r/L)
                                       // = 35.5 deg, the tangent wedge's (docs/hardware.md §14)
  double nose_width = 0.02;            // m, blunt: width of the flat across the nose (EST)
  double blade_width = 0.10;           // m, plough: blade length across the front (EST)
  double blade_distance = 0.09;        // m, plough: blade ahead of the centre (EST)
  double height = 0.025;               // m, band height; docs/hardware.md §15 (EST)
  double clearance = 0.002;            // m, band bottom over the floor; docs/hardware.md §15
  double thickness = 0.005;            // m, foam board; docs/hardware.md §14 (EST)
  double friction = 0.4;               // -, foam on pucks, robots, walls; docs/hardware.md §15
  double plate_bottom = 0.040;         // m, acrylic plate on the board stack (generate.py)
  double plate_thickness = 0.003;      // m, docs/hardware.md §1 "2-3 mm acrylic" (EST)
  int arc_segments = 64;               // segments on the circular arc (generate.py)
};

const char* styleName(WedgeStyle s);
// "tangent", "blunt", "wide", "asymmetric", "plough", "none"
const std::vector<std::string>& styleNames();

// A problem with a SkirtDef: the field (a SKIRT.yaml key) and what it should be.
struct Problem {
  std::string field;
  std::string expected;
};

// Every rule a skirt must meet to be built; empty when valid.
std::vector<Problem> problems(const SkirtDef& def);

// The outer edge, counter-clockwise seen from above, starting at the first corner (or at +x for
// the circle alone). on_arc[i]: vertex i lies on the circle (smooth), else it is a corner.
struct Outline {
  std::vector<Vec2> points;
  std::vector<bool> on_arc;
};

// Triangle mesh: every triangle corner refers to a position and a normal.
struct TriMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  struct Corner {
    int position;
    int normal;
  };
  std::vector<std::array<Corner, 3>> triangles;
};

// A right prism: a convex CCW polygon extruded from z0 to z1 (a collision piece).
struct Prism {
  std::vector<Vec2> polygon;
  double z0 = 0.0;                   // m
  double z1 = 0.0;                   // m
  std::vector<Vec3> points() const;  // the 2n corners
};

struct SkirtGeometry {
  SkirtDef def;
  Outline outline;                   // outer edge of the band
  Outline inner;                     // inner edge, outline offset inward by the thickness
  std::vector<Vec2> corners;         // the front shape's corner points (empty for none)
  std::vector<Vec2> tangent_points;  // where the front shape meets the circle, CW one first
  // Collision: a cylinder of `radius` from clearance to clearance + height (the circle) plus
  // convex prisms for the front shape outside it; their union is exactly the outline.
  std::vector<Prism> pieces;
  double bottom() const { return def.clearance; }
  double top() const { return def.clearance + def.height; }
};

// Throws std::invalid_argument when problems(def) is not empty (callers validate first).
SkirtGeometry buildSkirt(const SkirtDef& def);

// Vertical band of the board thickness between outline and inner, closed (walls, top, bottom).
TriMesh bandMesh(const SkirtGeometry& g);
// The acrylic plate: the outline filled, plate_bottom to plate_bottom + plate_thickness.
TriMesh plateMesh(const SkirtGeometry& g);
// A closed prism mesh (for a collision piece written as OBJ).
TriMesh prismMesh(const Prism& p);

// True when the point (robot frame) lies inside the outer outline.
bool insideOutline(const Outline& o, const Vec2& p);
// Signed distance from the point to the outline: negative inside.
double signedDistance(const Outline& o, const Vec2& p);

}  // namespace zt::skirt
