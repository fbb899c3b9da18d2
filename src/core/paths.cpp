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
  // A path the system cannot even look up (a name over 255 bytes) exists nowhere: the caller's
  // open then fails with its own InputError, instead of fs::exists throwing filesystem_error.
  const auto exists = [](const fs::path& q) {
    std::error_code ec;
    return fs::exists(q, ec);
  };
  if (exists(p)) return p;
  if (exists(beside)) return beside;
  if (exists(sourceRoot() / p)) return sourceRoot() / p;
  return beside;
}

}  // namespace zt
