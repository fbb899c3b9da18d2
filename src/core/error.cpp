#include "core/error.hpp"

#include <cstdio>
#include <utility>

namespace zt {
namespace {

// Loaders quote the input they reject (a parser's message names the offending character), and that
// input may hold any byte: a newline, a NUL that would cut the printed line short, a terminal
// escape. Every control byte is shown as an escape, so the message is one printable line whatever
// the input. Backslashes are left alone, so escaping an already escaped part changes nothing.
std::string printable(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
  }
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::string field, std::string expected)
    : InputError(Parts{printable(std::move(file)), printable(std::move(field)),
                       printable(std::move(expected))}) {}

InputError::InputError(Parts p)
    : std::runtime_error("zumotwin: " + p.file + ": " + p.field + ": " + p.expected),
      file_(std::move(p.file)),
      field_(std::move(p.field)),
      expected_(std::move(p.expected)) {}

}  // namespace zt
