#pragma once
// Resolves project-relative paths (urdf/..., worlds/..., models/...) the way a user expects: a path
// that exists relative to the current directory wins; otherwise it is taken relative to the file
// that names it; last, relative to the project's source root baked in at build time.
#include <filesystem>
#include <string>

namespace zt {

std::filesystem::path sourceRoot();

// `ref` as written in `referrer` (a world file, a URDF); returns the path that exists, or the
// referrer-relative candidate when none does (so the error names a sensible path).
std::filesystem::path resolvePath(const std::string& ref, const std::filesystem::path& referrer);

}  // namespace zt
