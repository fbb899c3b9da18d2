#include "core/paths.hpp"

namespace zt {

std::filesystem::path sourceRoot() {
  return ZUMOTWIN_SOURCE_ROOT;
}

std::filesystem::path resolvePath(const std::string& ref, const std::filesystem::path& referrer) {
  namespace fs = std::filesystem;
  const fs::path p(ref);
  if (p.is_absolute()) return p;
  const fs::path beside = referrer.parent_path() / p;
  if (fs::exists(p)) return p;
  if (fs::exists(beside)) return beside;
  if (fs::exists(sourceRoot() / p)) return sourceRoot() / p;
  return beside;
}

}  // namespace zt
