#pragma once
// Running the zumotwin executable from a test as a user would (ZUMOTWIN_EXE is the target's path,
// set by the test's CMakeLists): exit code and stderr, and the bad-input contract of every command.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace zt::test {

struct CliResult {
  int code;         // exit status, -1 if the process did not exit normally
  std::string err;  // everything it wrote to stderr
};

// Runs `zumotwin ARGS` through the shell (stdout discarded).
inline CliResult runZumotwin(const std::string& args) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("zt_cli_err_" + std::to_string(::getpid()));
  const std::string cmd =
      std::string(ZUMOTWIN_EXE) + " " + args + " >/dev/null 2>" + err_file.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

// Bad input: exit 2 and exactly one stderr line containing `expected_text`
// (e.g. "zumotwin: <file>: <field>: " or ": <field>: ").
inline void expectOneLineInputError(const std::string& args, const std::string& expected_text,
                                    bool at_start = false) {
  const CliResult r = runZumotwin(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  if (at_start) {
    EXPECT_EQ(r.err.rfind(expected_text, 0), 0u) << r.err;
  } else {
    EXPECT_NE(r.err.find(expected_text), std::string::npos) << r.err;
  }
}

}  // namespace zt::test
