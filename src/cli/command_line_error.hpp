#pragma once
// The command line's bad input as main.cpp prints it (exit 2), shared with the cli fuzz target so
// both hold the same contract: one line `zumotwin: <file>: <field>: <expected>`.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "cli/command.hpp"
#include "core/error.hpp"

namespace zt::cli {

// A command line CLI11 rejected: `zumotwin: command line: <what CLI11 says>: see `zumotwin
// --help``. CLI11 quotes the arguments it rejects, which may hold any byte; InputError keeps the
// message on one printable line.
inline InputError commandLineError(const CLI::ParseError& e) {
  return InputError("command line", e.what(), "see `zumotwin --help`");
}

// Runs a parsed command. A filesystem error is a path the user gave that the system refuses (an
// --out folder whose name is over 255 bytes, a folder under a file, no permission): bad input
// naming that path, not an internal error.
inline int runCommand(const Command& c) {
  try {
    return c.run();
  } catch (const std::filesystem::filesystem_error& e) {
    const std::string path = e.path1().empty() ? "command line" : e.path1().string();
    throw InputError(path, "path", "a path the system accepts (" + e.code().message() + ")");
  }
}

}  // namespace zt::cli
