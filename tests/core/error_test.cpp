#include "core/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace zt {
namespace {

// Loaders quote the bytes they reject; the message must stay one printable line whatever they hold
// (fuzz finding tests/data/fuzz-regressions/signature/json-error-quotes-a-newline).
TEST(InputError, ControlBytesInAnyPartAreShownAsEscapesOnOneLine) {
  using namespace std::string_literals;  // "..."s keeps the NUL
  const InputError e("a\nb.json", "js\ron", "valid (bad \x01 at\0 line 2\t)"s);
  EXPECT_STREQ(e.what(), "zumotwin: a\\nb.json: js\\ron: valid (bad \\x01 at\\x00 line 2\\t)");
  EXPECT_EQ(e.file(), "a\\nb.json");
  EXPECT_EQ(e.field(), "js\\ron");
  EXPECT_EQ(e.expected(), "valid (bad \\x01 at\\x00 line 2\\t)");
}

TEST(InputError, PrintableTextIsKeptAsGivenAndReescapingChangesNothing) {
  const InputError once("w.yaml", "robots.count", "an integer >= 0, got \"-1\\n\"");
  EXPECT_STREQ(once.what(), "zumotwin: w.yaml: robots.count: an integer >= 0, got \"-1\\n\"");
  const InputError again(once.file(), once.field(), once.expected());
  EXPECT_STREQ(again.what(), once.what());
}

}  // namespace
}  // namespace zt
