#pragma once
// What every fuzz target shares: the fuzzer's bytes as a file (the loaders read files), and the
// error contract every loader keeps (src/core/error.hpp): a valid input loads, a bad one throws
// zt::InputError whose message is one line `zumotwin: <file>: <field>: ...`. Anything else (another
// exception, a message over several lines or without a field) aborts, so libFuzzer records it as a
// crash and the regression replay fails.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace zt::fuzz {

// A scratch folder of this process, removed by nobody: libFuzzer runs millions of inputs in one
// process, and the same few file names are rewritten each time.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("zt_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = scratchDir() / name;
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

[[noreturn]] inline void contractBroken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz: error contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}

// An InputError's message as the CLI prints it: one line, "zumotwin: " then file, field and what
// was expected, none of them empty.
inline void checkInputError(const InputError& e) {
  const std::string m = e.what();
  if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos)
    contractBroken("message over several lines", m);
  if (m.rfind("zumotwin: ", 0) != 0) contractBroken("message without zumotwin: prefix", m);
  if (e.file().empty() || e.field().empty() || e.expected().empty())
    contractBroken("message without a file, field or expectation", m);
}

// Runs `load`; an InputError is the expected answer to bad input, everything else breaks the
// contract.
template <typename F>
void expectContract(F&& load) {
  try {
    load();
  } catch (const InputError& e) {
    checkInputError(e);
  } catch (const std::exception& e) {
    contractBroken("uncaught exception (exit 1)", e.what());
  } catch (...) {
    contractBroken("uncaught exception (exit 1)", "not a std::exception");
  }
}

// Splits an input into a header (before the first line "---8<---") and the rest; no marker: an
// empty header.
inline std::pair<std::string_view, std::string_view> splitAtMarker(std::string_view in) {
  constexpr std::string_view kMarker = "---8<---\n";
  const std::size_t at = in.find(kMarker);
  if (at == std::string_view::npos) return {std::string_view(), in};
  return {in.substr(0, at), in.substr(at + kMarker.size())};
}

}  // namespace zt::fuzz
