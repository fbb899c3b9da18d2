#pragma once
// Small file helpers for the runner: whole-file text, written under NAME.part and renamed, so a
// reader never sees half a file; and CSV fields.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace zt::exp {

// A file streamed under NAME.part and renamed to NAME by commit(): until then no reader (nor a
// resumed run) takes it for a finished file. Throws std::runtime_error when it cannot write.
class PartFile {
 public:
  explicit PartFile(std::filesystem::path path);
  std::ofstream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path part_;
  std::ofstream out_;
};

void writeFileAtomically(const std::filesystem::path& path, const std::string& text);
std::string readTextFile(const std::filesystem::path& path);     // "" when missing
std::string csvField(const std::string& text);                   // quoted when it needs to be
std::vector<std::string> splitCsvLine(const std::string& line);  // handles quoted fields
// FNV-1a of `bytes` continuing from `h` (start: 0xcbf29ce484222325): content hashes of inputs.
std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes);

}  // namespace zt::exp
