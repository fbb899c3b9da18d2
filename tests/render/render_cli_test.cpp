// `zumotwin render` and `zumotwin teach` as a user runs them: outputs, bad input (exit 2, one
// line), the video, and the shipped signature file being what `teach` makes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "description/signature_file.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using Result = zt::test::CliResult;

Result zumotwin(const std::string& args) {
  return zt::test::runZumotwin(args);
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("zt_render_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

void expectInputError(const std::string& args, const std::string& field) {
  zt::test::expectOneLineInputError(args, ": " + field + ": ");
}

TEST(RenderCli, WritesTheOverheadAndOneRobotsRawAndBlockViews) {
  const fs::path out = scratch("one_robot");
  const Result r = zumotwin("render worlds/line.yaml --robot 1 --time 0.5 --width 200 --out " +
                            out.string() + " --set trial.duration=1");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"overhead_0.5.png", "robot1_raw_0.5.png", "robot1_blocks_0.5.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
  }
  EXPECT_EQ(files, 3);  // no other robot, no leftover .part
}

TEST(RenderCli, VideoOfTheWholeTrialAtTenFramesPerSecond) {
  const fs::path out = scratch("video");
  const Result r = zumotwin("render worlds/line.yaml --robot 0 --width 160 --video --out " +
                            out.string() + " --set trial.duration=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("trial.mp4 of 11 frames"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out / "trial.mp4"));
  EXPECT_GT(fs::file_size(out / "trial.mp4"), 1000u);
  EXPECT_FALSE(fs::exists(out / "trial.mp4.part"));
  EXPECT_TRUE(fs::exists(out / "overhead_0.png"));
  EXPECT_TRUE(fs::exists(out / "overhead_1.png"));
}

TEST(RenderCli, BadFlagsAndAnUnreadableFieldAreBadInput) {
  const std::string out = " --out " + scratch("bad").string();
  expectInputError("render worlds/line.yaml --robot 4" + out, "--robot");
  expectInputError("render worlds/line.yaml --robot -1" + out, "--robot");
  expectInputError("render worlds/line.yaml --time 241" + out, "--time");
  expectInputError("render worlds/line.yaml --time -1" + out, "--time");
  expectInputError("render worlds/line.yaml --set arena.field=no_such_field.png" + out,
                   "arena.field");
  expectInputError("render worlds/line.yaml --signatures no_such_file.json" + out, "file");
  // A fisheye wider than the renderer covers (138 deg across: its corners are 81 deg off axis).
  expectInputError("render worlds/line.yaml --set camera.lens.h_fov=2.4" + out,
                   "camera.lens.h_fov");
  expectInputError("run worlds/line.yaml --set camera.mode=rendered camera.lens.h_fov=2.4" + out,
                   "camera.lens.h_fov");
}

TEST(RenderCli, TeachReproducesTheShippedSignatureFile) {
  const fs::path out = scratch("teach") / "signatures.json";
  const Result r = zumotwin(
      "teach worlds/line.yaml --profile worlds/profiles/published.yaml --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto made = zt::desc::loadSignatures(out);
  const auto shipped = zt::desc::loadSignatures(ZT_SOURCE_ROOT "/worlds/pixy/signatures.json");
  ASSERT_EQ(made.size(), shipped.size());
  for (std::size_t i = 0; i < made.size(); ++i) {
    EXPECT_EQ(made[i].id, shipped[i].id);
    EXPECT_FLOAT_EQ(made[i].u_min, shipped[i].u_min);
    EXPECT_FLOAT_EQ(made[i].u_max, shipped[i].u_max);
    EXPECT_FLOAT_EQ(made[i].v_min, shipped[i].v_min);
    EXPECT_FLOAT_EQ(made[i].v_max, shipped[i].v_max);
  }
}

}  // namespace
