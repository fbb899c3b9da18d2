// The zumotwin executable as a user runs it: exit codes, the one-line error format, outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using Result = zt::test::CliResult;

Result zumotwin(const std::string& args) {
  return zt::test::runZumotwin(args);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("zt_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

// A bad-input case: exit 2 and exactly one line "zumotwin: <file>: <field>: <expected>".
void expectInputError(const std::string& args, const std::string& file, const std::string& field) {
  zt::test::expectOneLineInputError(args, "zumotwin: " + file + ": " + field + ": ", true);
}

TEST(Cli, MissingWorldFileIsBadInput) {
  expectInputError("run worlds/no_such_world.yaml", "worlds/no_such_world.yaml", "file");
}

TEST(Cli, UnknownWorldKeyIsBadInput) {
  const auto w = writeFile("unknown.yaml", "robots:\n  cuont: 3\n");
  expectInputError("run " + w.string(), w.string(), "robots.cuont");
}

TEST(Cli, WrongTypeIsBadInput) {
  const auto w = writeFile("wrong_type.yaml", "robots:\n  count: many\n");
  expectInputError("run " + w.string(), w.string(), "robots.count");
}

TEST(Cli, NegativeCountIsBadInput) {
  const auto w = writeFile("negative.yaml", "pucks:\n  count: -3\n");
  expectInputError("run " + w.string(), w.string(), "pucks.count");
}

TEST(Cli, SetOfAnUnknownKeyIsBadInput) {
  expectInputError("run worlds/line.yaml --set physics.rat=100", "--set", "physics.rat");
}

TEST(Cli, BenchSetOfAnUnknownKeyIsBadInput) {
  expectInputError("bench --duration 0.1 --rendered-duration 0 --set physics.rat=100", "--set",
                   "physics.rat");
}

TEST(Cli, ProfileWithAnUnknownKeyIsBadInputNamingTheProfile) {
  const auto p = writeFile("typo_profile.yaml", "physics:\n  rat: 100\n");
  expectInputError("run worlds/line.yaml --profile " + p.string(), p.string(), "physics.rat");
  expectInputError("bench --duration 0.1 --rendered-duration 0 --profile " + p.string(), p.string(),
                   "physics.rat");
}

TEST(Cli, ProfileWithABadValueIsBadInputNamingTheProfile) {
  const auto p = writeFile("bad_value_profile.yaml", "physics.contact_erp: 1.5\n");
  expectInputError("kinematic worlds/line.yaml --profile " + p.string(), p.string(),
                   "physics.contact_erp");
}

TEST(Cli, MissingProfileIsBadInput) {
  expectInputError("run worlds/line.yaml --profile no_such_profile.yaml", "no_such_profile.yaml",
                   "file");
}

// A profile is the same overlay as --set: the same keys give the same trial, and --set wins.
TEST(Cli, RunWithAProfileIsRunWithTheSameSets) {
  const auto p = writeFile("short_profile.yaml", "trial: {duration: 0.5}\nrobots.count: 2\n");
  const fs::path a = scratch("profile_run"), b = scratch("set_run"), c = scratch("both_run");
  ASSERT_EQ(zumotwin("run worlds/line.yaml --profile " + p.string() + " --out " + a.string()).code,
            0);
  ASSERT_EQ(zumotwin("run worlds/line.yaml --set trial.duration=0.5 --set robots.count=2 --out " +
                     b.string())
                .code,
            0);
  ASSERT_EQ(zumotwin("run worlds/line.yaml --profile " + p.string() +
                     " --set robots.count=3 --out " + c.string())
                .code,
            0);
  const auto ja = nlohmann::json::parse(std::ifstream(a / "summary.json"));
  const auto jb = nlohmann::json::parse(std::ifstream(b / "summary.json"));
  const auto jc = nlohmann::json::parse(std::ifstream(c / "summary.json"));
  EXPECT_EQ(ja["state_hash"], jb["state_hash"]);
  EXPECT_EQ(ja["robots"].size(), 2u);
  EXPECT_EQ(jc["robots"].size(), 3u);
}

TEST(Cli, ContactErpAboveOneIsBadInput) {
  expectInputError("run worlds/line.yaml --set physics.contact_erp=1.5", "--set",
                   "physics.contact_erp");
}

TEST(Cli, MalformedSetIsBadInput) {
  const Result r = zumotwin("run worlds/line.yaml --set robots.count");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("zumotwin: --set: ", 0), 0u) << r.err;
}

TEST(Cli, UnknownFlagIsBadInput) {
  const Result r = zumotwin("run worlds/line.yaml --sed 3");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("zumotwin: command line: ", 0), 0u) << r.err;
}

// CLI11 and the loaders quote what they reject; a line break or another control byte in it is shown
// as an escape, so the error stays one line (fuzz/README.md, "Findings, fixed").
TEST(Cli, ControlBytesInARejectedArgumentStayOnTheErrorLine) {
  zt::test::expectOneLineInputError(
      "run worlds/line.yaml --seed \"$(printf '1\\nx')\"",
      "zumotwin: command line: Could not convert: --seed = 1\\nx: ", true);
  zt::test::expectOneLineInputError("run \"$(printf 'no\\nsuch.yaml')\"",
                                    "zumotwin: no\\nsuch.yaml: file: ", true);
  zt::test::expectOneLineInputError("run worlds/line.yaml --set \"$(printf 'robots.count=\\r')\"",
                                    "zumotwin: --set: robots.count: ", true);
}

TEST(Cli, AnOutputFolderTheSystemRefusesIsBadInput) {
  const std::string too_long(300, 'a');  // a name over the 255 bytes a file name may have
  const Result r = zumotwin("run worlds/line.yaml --set trial.duration=0.1 --out " + too_long);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(too_long + ": path: a path the system accepts ("), std::string::npos)
      << r.err;
}

TEST(Cli, UrdfWithoutTheExpectedFrameIsBadInput) {
  std::ifstream in(std::string(ZT_SOURCE_ROOT) + "/urdf/zumo32u4.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Rename the DN3 line-sensor frame: the robot loses a frame the sensors need.
  for (std::size_t at; (at = urdf.find("\"line_sensor_dn3\"")) != std::string::npos;) {
    urdf.replace(at, 17, "\"line_sensor_dnX\"");
  }
  const auto models = fs::path(ZT_SOURCE_ROOT) / "models";
  for (std::size_t at = 0; (at = urdf.find("../models/", at)) != std::string::npos;) {
    urdf.replace(at, 10, models.string() + "/");
    at += models.string().size();
  }
  const auto u = writeFile("no_dn3.urdf", urdf);
  const auto w = writeFile("no_dn3.yaml", "robots:\n  urdf: " + u.string() + "\n");
  expectInputError("run " + w.string(), u.string(), "link line_sensor_dn3");
}

TEST(Cli, UnreadableMeshIsBadInput) {
  const auto mesh = writeFile("broken.obj", "this is not a mesh\nv 1 2\nf 9 9 9\n");
  const auto u =
      writeFile("broken_mesh.urdf",
                "<robot name=\"p\"><link name=\"puck\"><inertial><mass value=\"0.004\"/>"
                "<inertia ixx=\"1e-7\" iyy=\"1e-7\" izz=\"1e-7\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
                "</inertial><collision><geometry><mesh filename=\"" +
                    mesh.string() + "\"/></geometry></collision></link></robot>");
  const auto w = writeFile("broken_mesh.yaml", "pucks:\n  urdf: " + u.string() + "\n");
  const Result r = zumotwin("run " + w.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("zumotwin: " + mesh.string() + ": ", 0), 0u) << r.err;
}

TEST(Cli, RunWritesSummaryAndTraceAndNoPartFiles) {
  const fs::path out = scratch("run_out");
  fs::remove_all(out);
  const Result r =
      zumotwin("run worlds/line.yaml --set trial.duration=2 --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "trace.csv"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".part");
  const auto j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), 2.0, 1e-9);
  for (const char* key : {"wall_time_s", "real_time_factor", "robots", "pucks", "escaped_pucks",
                          "max_penetration_m", "nan_count"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["robots"].size(), 4u);
  EXPECT_EQ(j["robots"][0]["pose"].size(), 3u);
  EXPECT_EQ(j["robots"][0]["encoders"].size(), 2u);
  EXPECT_EQ(j["pucks"].size(), 40u);
  ASSERT_TRUE(fs::exists(out / "metrics.csv"));  // line.yaml has arena.eval
  for (const char* key :
       {"pucks_in_goal", "pucks_wholly_in_goal", "proportion_in_goal", "stuck_events",
        "recovery_episodes", "recovery_time", "stuck_per_robot"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["stuck_per_robot"].size(), 4u);
}

TEST(Cli, FieldWritesTheFieldAndTheEvalMask) {
  const fs::path out = scratch("field_out");
  fs::remove_all(out);
  const Result r = zumotwin("field worlds/fields/line/shape.yaml --width 96 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "field.png"));
  EXPECT_TRUE(fs::exists(out / "eval.png"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".part");
}

// worlds/fields/*/{field,eval}.png are exactly what the command makes from the shape beside them
// (scripts/make-fields.sh), so a shipped image never drifts from its shape or the generator.
TEST(Cli, ShippedFieldsAreWhatTheFieldCommandMakes) {
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  for (const char* name : {"line", "L", "ring", "square"}) {
    const fs::path shipped = fs::path("worlds/fields") / name;
    const fs::path out = scratch(std::string("regen_") + name);
    ASSERT_EQ(
        zumotwin("field " + (shipped / "shape.yaml").string() + " --out " + out.string()).code, 0);
    EXPECT_EQ(bytes(out / "field.png"), bytes(shipped / "field.png")) << name;
    EXPECT_EQ(bytes(out / "eval.png"), bytes(shipped / "eval.png")) << name;
    EXPECT_LT(fs::file_size(shipped / "field.png"), 1u << 20);
  }
}

TEST(Cli, BadShapesAreBadInput) {
  const auto one =
      writeFile("one_point.yaml", "shapes: [{type: polyline, points: [[0.1, 0.1]], width: 0.1}]\n");
  expectInputError("field " + one.string() + " --out " + scratch("f1").string(), one.string(),
                   "shapes[0].points");
  const auto type = writeFile("spiral.yaml", "shapes: [{type: spiral, center: [0.5, 0.5]}]\n");
  expectInputError("field " + type.string() + " --out " + scratch("f2").string(), type.string(),
                   "shapes[0].type");
  const auto neg = writeFile("negative_width.yaml",
                             "shapes: [{type: segment, from: [0, 0], to: [1, 0], width: -0.1}]\n");
  expectInputError("field " + neg.string() + " --out " + scratch("f3").string(), neg.string(),
                   "shapes[0].width");
}

TEST(Cli, KinematicWithoutAFieldOrWithABadStartIsBadInput) {
  expectInputError("kinematic worlds/line.yaml --set 'arena.field=\"\"' --set 'arena.eval=\"\"'",
                   "worlds/line.yaml", "arena.field");
  expectInputError("kinematic worlds/line.yaml --start 1,2", "--start", "--start");
  expectInputError("kinematic worlds/line.yaml --geometry tri", "--geometry", "--geometry");
}

TEST(Cli, KinematicPrintsOneRowPerStart) {
  const fs::path out = scratch("kinematic.txt");
  ASSERT_EQ(std::system((std::string(ZUMOTWIN_EXE) +
                         " kinematic worlds/line.yaml --duration 2 --settle 0 --start 0.3,0.2,0 "
                         "--start 1.2,0.7,3 > " +
                         out.string())
                            .c_str()),
            0);
  std::ifstream in(out);
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += line.rfind("[", 0) == 0 ? 1 : 0;
  EXPECT_EQ(rows, 2);
}

TEST(Cli, FieldAndEvalOfDifferentSizesAreBadInput) {
  const fs::path small = scratch("small_field");
  ASSERT_EQ(zumotwin("field worlds/fields/line/shape.yaml --width 48 --out " + small.string()).code,
            0);
  const auto w = writeFile("mismatch.yaml", "arena:\n  field: " + (small / "field.png").string() +
                                                "\n  eval: worlds/fields/line/eval.png\n");
  const Result r = zumotwin("run " + w.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("zumotwin: " + w.string() + ": arena.eval: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("field.png"), std::string::npos) << r.err;  // names both images
  EXPECT_NE(r.err.find("eval.png"), std::string::npos) << r.err;
}

TEST(Cli, ListPrintsEveryKeyTheIssueNames) {
  const fs::path out = scratch("list.txt");
  ASSERT_EQ(std::system((std::string(ZUMOTWIN_EXE) + " list > " + out.string()).c_str()), 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key :
       {"arena.tv", "robots.count", "robots.urdf", "robots.poses", "robots.controller",
        "pucks.count", "pucks.urdf", "pucks.poses", "pucks.min_wall_distance", "trial.duration",
        "trial.seed", "physics.rate"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

}  // namespace
