#include "description/body_description.hpp"

namespace zt::desc {

const Frame* BodyDescription::findFrame(const std::string& link_name) const {
  for (const Frame& f : frames) {
    if (f.name == link_name) return &f;
  }
  return nullptr;
}

}  // namespace zt::desc
