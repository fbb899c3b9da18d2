#pragma once
// The sim-to-real validation report: DIR/report.md from the folders of the paper's studies
// (worlds/experiments/*.yaml, told apart by their `report:` field). Table I of the paper (its
// hardware trials) beside the twin's numbers, and each qualitative claim of the paper marked holds
// or does not hold with the numbers that decide it. A study whose folder is not given, or whose
// runs lack a metric, is reported as not measured.
#include <filesystem>
#include <vector>

namespace zt::exp {

// Writes `out` (default: the first folder's report.md); throws InputError for a folder that is not
// an experiment folder.
void writeReport(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace zt::exp
