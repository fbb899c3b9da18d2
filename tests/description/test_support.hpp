#pragma once
// Shared by the description tests: fixture paths and catching the InputError a call must throw.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace zt::desc::test {

inline std::filesystem::path data(const std::string& rel) {
  return std::filesystem::path(ZT_TEST_DATA) / "description" / rel;
}

inline bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

inline bool startsWith(const std::string& s, const std::string& head) {
  return s.rfind(head, 0) == 0;
}

// Runs f, which must throw zt::InputError; returns it (an empty error and a test failure
// otherwise). Every error message must stay on one line.
template <class F>
InputError inputError(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "expected a zt::InputError";
  return InputError("", "", "");
}

}  // namespace zt::desc::test
