#pragma once
// Plain-text Wavefront OBJ (one object, v / vn / f v//vn, metres) with a comment header, the format
// of models/*.obj, so assimp loads it like every other mesh.
#include <string>
#include <vector>

#include "skirt/skirt.hpp"

namespace zt::skirt {

// header: comment lines (without "# "), e.g. the skirt's parameters.
std::string objText(const TriMesh& mesh, const std::vector<std::string>& header);
// The SKIRT parameters as comment lines ("radius 0.069 m", ...).
std::vector<std::string> parameterLines(const SkirtDef& def);

}  // namespace zt::skirt
