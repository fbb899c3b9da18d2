#pragma once
// Small file helpers for the runner: whole-file text, written under NAME.part and renamed, so a
// reader never sees half a file; and CSV fields.
#include <filesystem>
#include <string>
#include <vector>

namespace zt::exp {

void writeFileAtomically(const std::filesystem::path& path, const std::string& text);
std::string readTextFile(const std::filesystem::path& path);     // "" when missing
std::string csvField(const std::string& text);                   // quoted when it needs to be
std::vector<std::string> splitCsvLine(const std::string& line);  // handles quoted fields

}  // namespace zt::exp
