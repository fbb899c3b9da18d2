#pragma once
// Bad input (a world file, URDF, mesh, image or flag) is reported as InputError and printed by the
// CLI as `zumotwin: <file>: <field>: <what was expected>` with exit code 2. The message is always
// one printable line: control bytes in any part (quoted input) are shown as escapes (\n, \x00).
#include <stdexcept>
#include <string>

namespace zt {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, std::string expected);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }

 private:
  struct Parts {
    std::string file, field, expected;
  };
  explicit InputError(Parts p);

  std::string file_;
  std::string field_;
  std::string expected_;
};

}  // namespace zt
