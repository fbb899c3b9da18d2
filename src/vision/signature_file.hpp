#pragma once
// Signature files: the taught signatures as JSON, so a teaching run's result can be reused.
//
//   { "signatures": [ { "id": 1, "u_min": 0.52, "u_max": 0.61, "v_min": -0.04, "v_max": 0.03,
//                       "range": 3.0 }, ... ] }
//
// id is an integer 1..7, each used at most once; u_min <= u_max and v_min <= v_max (chroma,
// dimensionless, see signature.hpp); range is optional (default 3.0) and must be >= 0.
#include <filesystem>
#include <vector>

#include "vision/signature.hpp"

namespace zt::vision {

// Throws zt::InputError(path, "file", ...) when the file cannot be written.
void saveSignatures(const std::filesystem::path& path, const std::vector<Signature>& sigs);

// Throws zt::InputError(path, field, expected) for a file that cannot be read or parsed, or whose
// content breaks the rules above; field is a JSON path such as "signatures[1].u_max".
std::vector<Signature> loadSignatures(const std::filesystem::path& path);

}  // namespace zt::vision
