#pragma once
// Pixy signature files: the taught colour signatures, so a teaching run's result can be reused.
// JSON layout (parsed with yaml-cpp, for which JSON is valid YAML):
//
//   { "signatures": [ { "id": 1, "u_min": 0.52, "u_max": 0.61, "v_min": -0.04, "v_max": 0.03,
//                       "range": 3.0 }, ... ] }
//
// id is an integer 1..7, each used at most once; u_min <= u_max and v_min <= v_max (chroma,
// dimensionless, see vision/signature.hpp); range is optional (default 3.0) and must be >= 0.
// The file maps onto vision::Signature, the plain struct the Pixy emulation receives, as world
// files map onto control/params.hpp.
#include <filesystem>
#include <vector>

#include "vision/signature.hpp"

namespace zt::desc {

// Throws zt::InputError(path, "file", ...) when the file cannot be written.
void saveSignatures(const std::filesystem::path& path, const std::vector<vision::Signature>& sigs);

// Throws zt::InputError(path, field, expected) for a file that cannot be read or parsed, or whose
// content breaks the rules above; field is a path such as "signatures[1].u_max".
std::vector<vision::Signature> loadSignatures(const std::filesystem::path& path);

}  // namespace zt::desc
