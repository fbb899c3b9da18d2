#include "core/error.hpp"

namespace zt {

InputError::InputError(std::string file, std::string field, std::string expected)
    : std::runtime_error("zumotwin: " + file + ": " + field + ": " + expected),
      file_(std::move(file)),
      field_(std::move(field)),
      expected_(std::move(expected)) {}

}  // namespace zt
