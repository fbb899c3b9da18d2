#pragma once
// Tiny experiments for the runner tests: 1 robot, a few pucks, 1 s, no trace.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace zt::exp::test {

namespace fs = std::filesystem;

inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("zt_exp_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

inline fs::path writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline const char* kTinyWorld = R"(arena: {tv: urdf/lg_75uk6190.urdf}
robots: {count: 1, urdf: urdf/zumo32u4.urdf, controller: {type: wander}}
pucks: {count: 3, urdf: urdf/lego_4x4_brick.urdf}
trial: {duration: 1, seed: 1, record_rate: 0}
)";

// A world and an experiment over it in `dir`: 2 conditions x `trials` trials of `duration` s.
inline fs::path tinyExperiment(const fs::path& dir, int trials = 2, double duration = 1.0,
                               const std::string& extra = "") {
  writeFile(dir / "tiny_world.yaml", kTinyWorld);
  return writeFile(
      dir / "tiny.yaml",
      "world: tiny_world.yaml\ngrid:\n  pucks.count: [2, 3]\ntrials: " + std::to_string(trials) +
          "\nseed: 7\nduration: " + std::to_string(duration) + "\n" + extra);
}

}  // namespace zt::exp::test
