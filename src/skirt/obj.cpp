#include "skirt/obj.hpp"

#include <cstdio>

namespace zt::skirt {
namespace {

// Fixed 1 um resolution as models/generate.py writes it; never "-0.000000".
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  const std::string s(buf);
  return s == "-0.000000" ? "0.000000" : s;
}

std::string vec(const Vec3& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string param(const char* name, double v, const char* unit) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %.9g%s%s", name, v, *unit ? " " : "", unit);
  return buf;
}

}  // namespace

std::string objText(const TriMesh& mesh, const std::vector<std::string>& header) {
  std::string out;
  for (const std::string& h : header) {
    out.append(h.empty() ? "#" : "# ").append(h).append("\n");
  }
  out += "# " + std::to_string(mesh.positions.size()) + " vertices, " +
         std::to_string(mesh.triangles.size()) + " triangles\n";
  for (const Vec3& p : mesh.positions) out += "v " + vec(p) + "\n";
  for (const Vec3& n : mesh.normals) out += "vn " + vec(n) + "\n";
  for (const auto& t : mesh.triangles) {
    out += "f";
    for (const TriMesh::Corner& c : t) {
      char ref[48];
      std::snprintf(ref, sizeof ref, " %d//%d", c.position + 1, c.normal + 1);
      out += ref;
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> parameterLines(const SkirtDef& d) {
  std::vector<std::string> lines{"Skirt '" + d.name + "', style " + styleName(d.style) +
                                     " (zumotwin skirt; robot frame, metres, z up)",
                                 param("radius", d.radius, "m")};
  switch (d.style) {
    case WedgeStyle::Tangent:
      lines.push_back(param("apex_distance", d.apex_distance, "m"));
      break;
    case WedgeStyle::Blunt:
      lines.push_back(param("apex_distance", d.apex_distance, "m"));
      lines.push_back(param("nose_width", d.nose_width, "m"));
      break;
    case WedgeStyle::Wide:
      lines.push_back(param("apex_half_angle", d.apex_half_angle, "rad"));
      break;
    case WedgeStyle::Asymmetric:
      lines.push_back(param("apex_distance", d.apex_distance, "m"));
      lines.push_back(param("apex_offset", d.apex_offset, "m"));
      break;
    case WedgeStyle::Plough:
      lines.push_back(param("blade_distance", d.blade_distance, "m"));
      lines.push_back(param("blade_width", d.blade_width, "m"));
      break;
    case WedgeStyle::None:
      break;
  }
  for (const std::string& s :
       {param("height", d.height, "m"), param("clearance", d.clearance, "m"),
        param("thickness", d.thickness, "m"), param("friction", d.friction, ""),
        param("arc_segments", d.arc_segments, "")})
    lines.push_back(s);
  return lines;
}

}  // namespace zt::skirt
