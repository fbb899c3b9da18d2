#include "description/world_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/paths.hpp"
#include "description/key_registry.hpp"
#include "test_support.hpp"

namespace zt::desc {
namespace {

using test::data;
using test::endsWith;
using test::inputError;
using test::startsWith;

const std::filesystem::path kMinimal = data("worlds/minimal.yaml");

std::map<std::string, std::string> valuesOf(const WorldDescription& w) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : worldValues(w)) out[k] = v;
  return out;
}

InputError worldError(const std::string& fixture, std::vector<Override> overrides = {}) {
  return inputError([&] { loadWorld(data("worlds/" + fixture), overrides); });
}

InputError setError(const std::string& key, const std::string& value) {
  return inputError([&] { loadWorld(kMinimal, {Override{key, value}}); });
}

TEST(WorldLoader, MinimalWorldTakesEveryOtherValueFromTheStructDefaults) {
  const WorldDescription w = loadWorld(kMinimal);
  auto loaded = valuesOf(w);
  auto defaults = valuesOf(WorldDescription{});
  for (const char* path_key : {"arena.tv", "robots.urdf", "pucks.urdf"}) {
    EXPECT_NE(loaded[path_key], defaults[path_key]);
    loaded.erase(path_key);
    defaults.erase(path_key);
  }
  EXPECT_EQ(loaded, defaults);
  EXPECT_TRUE(endsWith(w.file, "minimal.yaml"));
  EXPECT_TRUE(std::holds_alternative<ctl::WanderParams>(w.robots.controller));
}

Iso3 opticalFrame(const WorldDescription& w) {
  const Frame* f = w.robots.body.findFrame("pixy_optical");
  return f ? f->pose : Iso3::Identity();
}

TEST(WorldLoader, NamingNoCameraMountKeepsTheRobotUrdfsCameraPose) {
  // The fixture robot's pixy link stands 0.03 m ahead, 0.06 m up, level; its lens 0.01 m ahead.
  const Vec3 lens = opticalFrame(loadWorld(kMinimal)).translation();
  EXPECT_NEAR(lens.x(), 0.04, 1e-12);
  EXPECT_NEAR(lens.z(), 0.06, 1e-12);
}

TEST(WorldLoader, CameraMountMovesThePixyAndItsOpticalFrameTogether) {
  const WorldDescription w = loadWorld(
      kMinimal, {Override{"camera.mount.height", "0.10"}, Override{"camera.mount.pitch", "0.5"}});
  const Frame* pixy = w.robots.body.findFrame("pixy");
  ASSERT_NE(pixy, nullptr);
  EXPECT_NEAR(pixy->pose.translation().x(), 0.05, 1e-12);  // forward's default
  EXPECT_NEAR(pixy->pose.translation().z(), 0.10, 1e-12);
  const Iso3 optical = opticalFrame(w);
  // The lens stays 0.01 m along the camera's x, which now points 0.5 rad down.
  EXPECT_NEAR(optical.translation().x(), 0.05 + 0.01 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(optical.translation().z(), 0.10 - 0.01 * std::sin(0.5), 1e-12);
  const Vec3 view = optical.linear().col(2);  // the optical frame looks along its z
  EXPECT_NEAR(view.x(), std::cos(0.5), 1e-12);
  EXPECT_NEAR(view.y(), 0.0, 1e-12);
  EXPECT_NEAR(view.z(), -std::sin(0.5), 1e-12);
}

TEST(WorldLoader, ArenaSizeAndBodiesComeFromTheNamedUrdfs) {
  const WorldDescription w = loadWorld(kMinimal);
  EXPECT_NEAR(w.arena.width, 0.8, 1e-12);
  EXPECT_NEAR(w.arena.height, 0.5, 1e-12);
  EXPECT_EQ(w.arena.body.name, "test_tv");
  EXPECT_EQ(w.robots.body.name, "test_zumo");
  EXPECT_EQ(w.pucks.body.name, "test_puck");
  EXPECT_DOUBLE_EQ(w.pucks.body.mass, 0.003);
}

TEST(WorldLoader, FullWorldSetsEveryKeyItNames) {
  const WorldDescription w = loadWorld(data("worlds/full.yaml"));
  EXPECT_EQ(w.robots.count, 2);
  ASSERT_EQ(w.robots.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(w.robots.poses[1].x, 0.6);
  EXPECT_DOUBLE_EQ(w.robots.poses[1].yaw, 1.5);
  EXPECT_DOUBLE_EQ(w.robots.min_wall_distance, 0.08);
  EXPECT_DOUBLE_EQ(w.robots.control_rate, 25.0);
  const auto* scripted = std::get_if<ctl::ScriptedParams>(&w.robots.controller);
  ASSERT_NE(scripted, nullptr);
  ASSERT_EQ(scripted->steps.size(), 3u);
  EXPECT_DOUBLE_EQ(scripted->steps[1].t, 1.5);
  EXPECT_EQ(scripted->steps[1].left, -100);
  EXPECT_EQ(scripted->steps[1].right, 100);
  EXPECT_EQ(w.robots.motor.gear_ratio, 100);
  EXPECT_DOUBLE_EQ(w.robots.motor.free_speed, 0.3);
  EXPECT_DOUBLE_EQ(w.robots.motor.stall_force, 2.5);
  EXPECT_DOUBLE_EQ(w.robots.motor.time_constant, 0.04);
  EXPECT_DOUBLE_EQ(w.robots.drive.track_friction, 0.9);
  EXPECT_DOUBLE_EQ(w.robots.drive.steering_efficiency, 0.8);
  EXPECT_DOUBLE_EQ(w.robots.drive.sprocket_radius, 0.019);
  EXPECT_EQ(w.pucks.count, 3);
  ASSERT_EQ(w.pucks.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(w.pucks.poses[0].yaw, 0.0);  // [x, y] means yaw 0
  EXPECT_DOUBLE_EQ(w.pucks.poses[1].yaw, 0.7);
  EXPECT_DOUBLE_EQ(w.pucks.min_wall_distance, 0.06);
  EXPECT_DOUBLE_EQ(w.trial.duration, 30.0);
  EXPECT_EQ(w.trial.seed, 42u);
  EXPECT_EQ(w.trial.index, 7u);
  EXPECT_DOUBLE_EQ(w.trial.record_rate, 0.0);
  EXPECT_DOUBLE_EQ(w.physics.rate, 500.0);
  EXPECT_EQ(w.physics.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(w.physics.puck_friction, 0.3);
  EXPECT_DOUBLE_EQ(w.physics.puck_puck_friction, 0.45);
  EXPECT_DOUBLE_EQ(w.physics.skirt_friction, 0.5);
  EXPECT_DOUBLE_EQ(w.physics.skirt_skirt_friction, 0.25);
  EXPECT_DOUBLE_EQ(w.physics.wall_friction, 0.2);
  EXPECT_DOUBLE_EQ(w.physics.restitution, 0.05);
  EXPECT_DOUBLE_EQ(w.physics.contact_breaking_threshold, 0.001);
  EXPECT_DOUBLE_EQ(w.physics.broadphase_margin, 0.004);
  EXPECT_DOUBLE_EQ(w.physics.collision_margin, 0.0004);
  EXPECT_FALSE(w.physics.sleeping);
}

TEST(WorldLoader, UnknownWorldKeyIsRejectedWithItsDottedName) {
  const InputError e = worldError("unknown_key.yaml");
  EXPECT_TRUE(endsWith(e.file(), "unknown_key.yaml")) << e.file();
  EXPECT_EQ(e.field(), "robots.cuont");
  EXPECT_EQ(e.expected(), "a known key (see `zumotwin list`)");
}

TEST(WorldLoader, ArenaSizeIsNotAKeyAndSaysWhereItComesFrom) {
  const InputError e = setError("arena.width", "2.0");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "arena.width");
  EXPECT_TRUE(startsWith(e.expected(), "a known key (see `zumotwin list`)"));
  EXPECT_NE(e.expected().find("screen"), std::string::npos);
}

TEST(WorldLoader, WrongTypeIsRejectedWithTheExpectedType) {
  const InputError e = worldError("wrong_type.yaml");
  EXPECT_EQ(e.field(), "robots.count");
  EXPECT_TRUE(startsWith(e.expected(), "an integer")) << e.expected();
  EXPECT_NE(e.expected().find("four"), std::string::npos);

  EXPECT_TRUE(startsWith(setError("physics.rate", "fast").expected(), "a number"));
  EXPECT_TRUE(startsWith(setError("robots.count", "2.5").expected(), "an integer"));
  EXPECT_TRUE(
      startsWith(setError("robots.count", "\"4\"").expected(), "an integer"));  // quoted: a string
  EXPECT_TRUE(startsWith(setError("physics.sleeping", "yes").expected(), "true or false"));
  EXPECT_EQ(setError("robots.poses", "{x: 1}").expected(), "a list of [x, y, yaw], got a map");
  EXPECT_EQ(setError("robots.poses", "[[0.1, 0.1]]").field(),
            "robots.poses[0]");  // robots need a yaw
  EXPECT_EQ(setError("robots", "5").field(), "robots");
}

TEST(WorldLoader, NegativeCountIsRejected) {
  const InputError e = worldError("negative_count.yaml");
  EXPECT_TRUE(endsWith(e.file(), "negative_count.yaml"));
  EXPECT_EQ(e.field(), "pucks.count");
  EXPECT_EQ(e.expected(), "an integer >= 0, got -1");
}

TEST(WorldLoader, GearRatioOutsideFiftySeventyFiveHundredIsRejected) {
  const InputError e = worldError("bad_gear_ratio.yaml");
  EXPECT_EQ(e.field(), "robots.motor.gear_ratio");
  EXPECT_EQ(e.expected(), "one of 50, 75, 100, got 60");
}

TEST(WorldLoader, PoseCountMustEqualTheBodyCount) {
  const InputError e = worldError("poses_count_mismatch.yaml");
  EXPECT_TRUE(endsWith(e.file(), "poses_count_mismatch.yaml"));
  EXPECT_EQ(e.field(), "robots.poses");
  EXPECT_NE(e.expected().find("robots.count is 2"), std::string::npos) << e.expected();
  EXPECT_NE(e.expected().find("got 3 poses"), std::string::npos) << e.expected();

  const InputError pucks = setError("pucks.poses", "[[0.1, 0.1]]");
  EXPECT_EQ(pucks.field(), "pucks.poses");
}

TEST(WorldLoader, PoseOutsideTheArenaIsRejectedWithItsIndex) {
  const InputError e = worldError("pose_outside_arena.yaml");
  EXPECT_EQ(e.field(), "pucks.poses[1]");
  EXPECT_TRUE(startsWith(e.expected(), "a position inside the arena")) << e.expected();
}

// Walls moved out by arena.wall_offset let a body lie that far beyond the lit area, so a pose
// there is inside the arena; one more millimetre is not.
TEST(WorldLoader, PoseBeyondTheLitAreaIsInsideOnlyAsFarAsTheWallsStandOut) {
  const auto puckAt = [](const std::string& xy, const std::string& offset) {
    return std::vector<Override>{{"robots.count", "0"},
                                 {"pucks.count", "1"},
                                 {"pucks.poses", "[" + xy + "]"},
                                 {"arena.wall_offset", offset}};
  };
  EXPECT_NO_THROW(loadWorld(kMinimal, puckAt("[-0.009, 0.1]", "0.01")));
  const InputError e = inputError([&] { loadWorld(kMinimal, puckAt("[-0.011, 0.1]", "0.01")); });
  EXPECT_EQ(e.field(), "pucks.poses[0]");
  EXPECT_TRUE(startsWith(e.expected(), "a position inside the arena, x in [-0.01, "))
      << e.expected();
  EXPECT_THROW(loadWorld(kMinimal, puckAt("[-0.009, 0.1]", "0")), InputError);
}

TEST(WorldLoader, UnknownControllerTypeIsRejected) {
  const InputError e = worldError("unknown_controller.yaml");
  EXPECT_EQ(e.field(), "robots.controller.type");
  EXPECT_EQ(e.expected(), "one of constant, scripted, wander, oc2, got spiral");
}

TEST(WorldLoader, ControllerKeyOfAnotherTypeIsRejected) {
  const InputError e =
      setError("robots.controller.left", "100");  // the default controller is wander
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "robots.controller.left");
  EXPECT_EQ(e.expected(),
            "a key of the wander controller (cruise, turn, obstacle_level, turn_min, turn_max, "
            "random_turn_rate)");
  EXPECT_EQ(setError("robots.controller.seed", "3").field(),
            "robots.controller.seed");  // not a user key
}

TEST(WorldLoader, SetOfAnUnknownKeyIsRejectedAsComingFromSet) {
  const InputError e = setError("robots.cuont", "4");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "robots.cuont");
  EXPECT_EQ(e.expected(), "a known key (see `zumotwin list`)");
  EXPECT_EQ(setError("robots.count.x", "1").field(), "robots.count.x");  // nothing below a value
  EXPECT_EQ(setError("robots.motor", "{gear_rato: 50}").field(), "robots.motor.gear_rato");
  EXPECT_EQ(setError("robots.motor", "{gear_rato: 50}").file(), "--set");
}

TEST(WorldLoader, MalformedSetIsRejected) {
  const InputError e = inputError([] { parseOverride("robots.count"); });
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "robots.count");
  EXPECT_EQ(e.expected(), "KEY=VALUE");
  EXPECT_EQ(inputError([] { parseOverride("=4"); }).expected(), "KEY=VALUE");
  // An empty --set (fuzz/README.md) still names a field, so the error reads as the others do.
  EXPECT_EQ(inputError([] { parseOverride(""); }).field(), "an empty argument");

  const Override o = parseOverride("robots.poses=[[0.5, 0.4, 1.57]]");
  EXPECT_EQ(o.key, "robots.poses");
  EXPECT_EQ(o.value, "[[0.5, 0.4, 1.57]]");
  EXPECT_EQ(parseOverride("robots.controller={type: constant, left: 200}").value,
            "{type: constant, left: 200}");

  const InputError yaml = setError("robots.poses", "[[0.1, 0.2");
  EXPECT_EQ(yaml.file(), "--set");
  EXPECT_EQ(yaml.field(), "robots.poses");
  EXPECT_TRUE(startsWith(yaml.expected(), "a YAML value (")) << yaml.expected();
}

TEST(WorldLoader, SetAppliesNestedValuesAndLists) {
  const WorldDescription w = loadWorld(
      kMinimal,
      {parseOverride("robots.motor.gear_ratio=50"), parseOverride("robots.count=2"),
       parseOverride("robots.poses=[[0.1, 0.1, 0], [0.5, 0.4, 1.57]]"),
       parseOverride("robots.controller={type: constant, left: 200, right: -100}"),
       parseOverride("trial.seed=18446744073709551615"), parseOverride("physics.sleeping=false")});
  EXPECT_EQ(w.robots.motor.gear_ratio, 50);
  EXPECT_EQ(w.robots.count, 2);
  ASSERT_EQ(w.robots.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(w.robots.poses[1].y, 0.4);
  EXPECT_DOUBLE_EQ(w.robots.poses[1].yaw, 1.57);
  const auto* constant = std::get_if<ctl::ConstantParams>(&w.robots.controller);
  ASSERT_NE(constant, nullptr);
  EXPECT_EQ(constant->left, 200);
  EXPECT_EQ(constant->right, -100);
  EXPECT_EQ(w.trial.seed, 18446744073709551615ull);
  EXPECT_FALSE(w.physics.sleeping);
  // Keys the overrides do not touch keep the file's values.
  EXPECT_EQ(w.robots.drive.steering_efficiency, DriveDef{}.steering_efficiency);

  // A whole section replaces the file's section.
  const WorldDescription s =
      loadWorld(data("worlds/full.yaml"), {parseOverride("trial={duration: 5}")});
  EXPECT_DOUBLE_EQ(s.trial.duration, 5.0);
  EXPECT_EQ(s.trial.seed, TrialDef{}.seed);
  EXPECT_EQ(s.physics.solver_iterations, 20);
}

TEST(WorldLoader, SetOfAnotherControllerTypeStartsFromThatTypesDefaults) {
  const auto constant = data("worlds/constant_controller.yaml");
  const WorldDescription same =
      loadWorld(constant, {parseOverride("robots.controller.type=constant")});
  EXPECT_EQ(std::get<ctl::ConstantParams>(same.robots.controller).left, 150);

  const WorldDescription other =
      loadWorld(constant, {parseOverride("robots.controller.type=wander")});
  const auto& wander = std::get<ctl::WanderParams>(other.robots.controller);
  EXPECT_EQ(wander.cruise, ctl::WanderParams{}.cruise);
  EXPECT_EQ(wander.turn_max, ctl::WanderParams{}.turn_max);

  // The type applies first, so parameters set beside it survive whatever order they are given in.
  const WorldDescription mixed =
      loadWorld(constant, {parseOverride("robots.controller.cruise=120"),
                           parseOverride("robots.controller.type=wander")});
  EXPECT_EQ(std::get<ctl::WanderParams>(mixed.robots.controller).cruise, 120);
}

TEST(WorldLoader, Oc2ControllerTakesItsMasksRecoveryAndDriveCalibration) {
  const WorldDescription w = loadWorld(
      kMinimal, {parseOverride("robots.controller={type: oc2, puck_mask: 5, align_mask: 63, "
                               "recovery: false, gauge: 0.09}")});
  const auto& oc2 = std::get<ctl::Oc2Params>(w.robots.controller);
  EXPECT_EQ(oc2.puck_mask, 5);
  EXPECT_EQ(oc2.align_mask, 63);
  EXPECT_FALSE(oc2.recovery);
  EXPECT_DOUBLE_EQ(oc2.drive.gauge, 0.09);
  EXPECT_DOUBLE_EQ(oc2.v_max, ctl::Oc2Params{}.v_max);
}

TEST(WorldLoader, Oc2MasksOutsideSixBitsAreRejected) {
  const auto oc2 = parseOverride("robots.controller.type=oc2");
  for (const char* bad : {"robots.controller.puck_mask=64", "robots.controller.align_mask=-1"}) {
    try {
      loadWorld(kMinimal, {oc2, parseOverride(bad)});
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_TRUE(startsWith(e.expected(), "an integer in [0, 63]")) << e.expected();
    }
  }
}

TEST(WorldLoader, Oc2RecoveryRangesMustBeOrdered) {
  try {
    loadWorld(kMinimal, {parseOverride("robots.controller={type: oc2, recovery_speed_min: 0.2, "
                                       "recovery_speed_max: 0.1}")});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robots.controller.recovery_speed_max");
  }
}

TEST(WorldLoader, OutOfRangeValuesAreRejectedWithTheirKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"robots.count", "-2"},
      {"robots.min_wall_distance", "-0.01"},
      {"robots.motor.time_constant", "0"},
      {"robots.motor.free_speed", "-1"},
      {"robots.drive.track_friction", "-0.1"},
      {"robots.drive.steering_efficiency", "0"},
      {"robots.drive.steering_efficiency", "1.01"},
      {"robots.drive.sprocket_radius", "0"},
      {"trial.duration", "0"},
      {"trial.record_rate", "-1"},
      {"trial.seed", "-1"},
      {"physics.rate", "0"},
      {"robots.control_rate", "0"},
      {"physics.solver_iterations", "0"},
      {"physics.puck_friction", "-0.2"},
      {"physics.restitution", "1.5"},
      {"physics.contact_breaking_threshold", "0"},
      {"robots.controller", "{type: constant, left: 401}"},
      {"robots.controller", "{type: constant, right: 12.5}"},
      {"robots.controller", "{type: wander, cruise: -401}"},
      {"robots.controller", "{type: wander, obstacle_level: 7}"},
      {"robots.controller", "{type: wander, turn_min: 0}"},
  };
  for (const auto& [key, value] : bad) {
    const InputError e = setError(key, value);
    EXPECT_EQ(e.file(), "--set") << key << "=" << value;
    EXPECT_TRUE(startsWith(e.field(), key)) << key << "=" << value << " -> " << e.field();
  }
  EXPECT_EQ(setError("robots.controller", "{type: constant, left: 401}").expected(),
            "an integer in [-400, 400], got 401");
}

TEST(WorldLoader, PhysicsRateMustBeAWholeMultipleOfTheControlRate) {
  const double control = RobotsDef{}.control_rate;
  const InputError e = setError("physics.rate", std::to_string(control * 4.5));
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "physics.rate");
  EXPECT_TRUE(startsWith(e.expected(), "a whole multiple of robots.control_rate")) << e.expected();
  EXPECT_DOUBLE_EQ(
      loadWorld(kMinimal, {Override{"physics.rate", std::to_string(control * 7)}}).physics.rate,
      control * 7);
}

TEST(WorldLoader, BoundaryValuesAreAccepted) {
  const WorldDescription w = loadWorld(
      kMinimal,
      {parseOverride("robots.count=0"), parseOverride("pucks.count=0"),
       parseOverride("trial.record_rate=0"), parseOverride("robots.drive.steering_efficiency=1"),
       parseOverride("physics.restitution=0"),
       parseOverride("robots.controller={type: wander, cruise: -400, turn: 400, turn_min: 0.5, "
                     "turn_max: 0.5, random_turn_rate: 0}")});
  EXPECT_EQ(w.robots.count, 0);
  EXPECT_EQ(std::get<ctl::WanderParams>(w.robots.controller).cruise, -400);
}

TEST(WorldLoader, ScriptedStepsMustHaveStrictlyIncreasingTimes) {
  const InputError e =
      setError("robots.controller", "{type: scripted, steps: [[1, 0, 0], [1, 100, 100]]}");
  EXPECT_EQ(e.field(), "robots.controller.steps[1]");
  EXPECT_TRUE(startsWith(e.expected(), "a t greater than the previous step's")) << e.expected();
  EXPECT_EQ(setError("robots.controller", "{type: scripted, steps: [[0, 500, 0]]}").field(),
            "robots.controller.steps[0]");
  EXPECT_EQ(setError("robots.controller", "{type: scripted, steps: 3}").expected(),
            "a list of [t, left, right], got 3");
}

TEST(WorldLoader, WanderTurnMinMustNotExceedTurnMax) {
  const InputError e =
      setError("robots.controller", "{type: wander, turn_min: 2.0, turn_max: 1.0}");
  EXPECT_EQ(e.field(), "robots.controller.turn_max");
  EXPECT_TRUE(startsWith(e.expected(), "a number >= robots.controller.turn_min")) << e.expected();
}

TEST(WorldLoader, EmptyUrdfPathIsRejectedNamingTheKey) {
  const InputError e = setError("robots.urdf", "");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "robots.urdf");
  EXPECT_TRUE(startsWith(e.expected(), "a path to a URDF file")) << e.expected();
  EXPECT_EQ(setError("arena.tv", "\"\"").field(), "arena.tv");
}

TEST(WorldLoader, DuplicateKeyIsRejected) {
  const InputError e = setError("robots", "{count: 1, count: 2}");
  EXPECT_EQ(e.field(), "robots.count");
  EXPECT_TRUE(startsWith(e.expected(), "a key given once"));
}

TEST(WorldLoader, MissingOrMalformedWorldFileIsRejected) {
  const InputError missing = worldError("no_such_world.yaml");
  EXPECT_TRUE(endsWith(missing.file(), "no_such_world.yaml"));
  EXPECT_EQ(missing.field(), "file");
  EXPECT_TRUE(startsWith(missing.expected(), "a readable YAML world file (")) << missing.expected();

  const InputError malformed = worldError("malformed.yaml");
  EXPECT_EQ(malformed.field(), "file");
  EXPECT_TRUE(startsWith(malformed.expected(), "a readable YAML world file (yaml-cpp: "))
      << malformed.expected();
  EXPECT_NE(malformed.expected().find("line"), std::string::npos) << malformed.expected();
}

// A folder opens as a stream on Linux and fails only when read (the experiment fuzz target's
// finding: `world: worlds`); it is bad input like any other unreadable file.
TEST(WorldLoader, AFolderGivenAsTheWorldFileIsRejected) {
  const InputError e = inputError([&] { loadWorld(data("worlds")); });
  EXPECT_TRUE(endsWith(e.file(), "worlds"));
  EXPECT_EQ(e.field(), "file");
  EXPECT_EQ(e.expected(), "a readable YAML world file, got a folder");
}

// Every file a world names is read when the world loads, whether or not this run reads it: the
// default world (geometric camera, no rendering) still rejects a missing or corrupt field image,
// goal mask, skirt or signature file, and a URDF whose visual mesh (drawn only when rendering) is
// broken.
TEST(WorldLoader, EveryFileTheWorldNamesIsCheckedWhenItLoadsWhateverTheRunReads) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("zt_named_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string not_png = write("not_a.png", "not a PNG image\n");
  const std::string bad_skirt = write("bad_skirt.yaml", "name: [unclosed\n");
  const std::string bad_signatures =
      write("bad_signatures.json", "{\"signatures\": [{\"id\": 1}]}\n");
  const std::string missing = (dir / "absent.png").string();
  const std::pair<std::string, std::string> cases[] = {
      {"arena.field", not_png},
      {"arena.field", missing},
      {"arena.eval", not_png},
      {"arena.eval", missing},
      {"robots.skirt", bad_skirt},
      {"robots.skirt", (dir / "absent.yaml").string()},
      {"camera.signatures", bad_signatures},
      {"pucks.urdf", data("urdf/broken_mesh.urdf").string()},
  };
  for (const auto& [key, path] : cases) {
    const InputError e = setError(key, path);
    const std::string named = key == "pucks.urdf" ? "broken.stl" : path;
    EXPECT_TRUE(endsWith(e.file(), named)) << key << " = " << path << ": " << e.what();
  }
  std::filesystem::remove_all(dir);
}

// worlds/fields/*/ hold each field image beside the shape file it was drawn from: the world
// brings the shape along (the trial measures an L by it); an image elsewhere has none, and a
// broken shape file fails the load as any file the world names does.
TEST(WorldLoader, TheShapeFileBesideTheFieldImageIsLoadedWithIt) {
  const WorldDescription l = loadWorld(kMinimal, {{"arena.field", "worlds/fields/L/field.png"}});
  ASSERT_TRUE(l.arena.field_shape);
  ASSERT_EQ(l.arena.field_shape->primitives.size(), 1u);
  EXPECT_EQ(l.arena.field_shape->primitives[0].type, ShapeType::Polyline);
  EXPECT_EQ(l.arena.field_shape->primitives[0].points.size(), 3u);
  EXPECT_FALSE(loadWorld(kMinimal).arena.field_shape) << "no field, no shape";

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("zt_field_shape_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(sourceRoot() / "worlds/fields/L/field.png", dir / "field.png",
                             std::filesystem::copy_options::overwrite_existing);
  const std::vector<Override> alone{{"arena.field", (dir / "field.png").string()}};
  EXPECT_FALSE(loadWorld(kMinimal, alone).arena.field_shape);
  std::ofstream(dir / "shape.yaml") << "shapes: [{type: polyline, points: [[0, 0], [1, 0]]}]\n";
  const InputError e = inputError([&] { loadWorld(kMinimal, alone); });
  EXPECT_TRUE(endsWith(e.file(), "shape.yaml")) << e.what();
  EXPECT_EQ(e.field(), "shapes[0].width");
  std::filesystem::remove_all(dir);
}

TEST(WorldLoader, UrdfErrorsNameTheUrdfFile) {
  const InputError e = setError("robots.urdf", "../urdf/robot_missing_dn3.urdf");
  EXPECT_TRUE(endsWith(e.file(), "robot_missing_dn3.urdf")) << e.file();
  EXPECT_EQ(e.field(), "link line_sensor_dn3");
}

}  // namespace
}  // namespace zt::desc

namespace zt::desc {
namespace {

TEST(WorldLoaderCamera, ImpossibleLensIsRejected) {
  // An equidistant lens of 172 deg across 320 px puts the image corners beyond 90 deg off axis.
  const InputError wide = setError("camera.lens.h_fov", "3.0");
  EXPECT_EQ(wide.field(), "camera.lens.h_fov");
  EXPECT_EQ(setError("camera.lens.h_fov", "0").field(), "camera.lens.h_fov");
  EXPECT_EQ(setError("camera.lens.model", "fisheye").field(), "camera.lens.model");
  EXPECT_TRUE(
      startsWith(setError("camera.lens.model", "fisheye").expected(), "equidistant or pinhole"));
  EXPECT_NO_THROW(
      loadWorld(kMinimal, {{"camera.lens.model", "pinhole"}, {"camera.lens.h_fov", "1.309"}}));
}

TEST(WorldLoaderCamera, UnreadableSignatureFileIsRejectedWhateverTheCameraMode) {
  const std::vector<Override> rendered{{"camera.mode", "rendered"},
                                       {"camera.signatures", "no_such_signatures.json"}};
  const InputError e = inputError([&] { loadWorld(kMinimal, rendered); });
  EXPECT_TRUE(endsWith(e.file(), "no_such_signatures.json")) << e.file();
  // Geometric mode does not use the file, but a world naming a bad one is still bad input.
  const InputError g = inputError([&] {
    loadWorld(kMinimal, {{"camera.signatures", "no_such_signatures.json"}});
  });
  EXPECT_TRUE(endsWith(g.file(), "no_such_signatures.json")) << g.file();
}

TEST(WorldLoaderCamera, PuckAndRobotSignaturesMustDiffer) {
  EXPECT_EQ(setError("camera.robot_signature", "1").field(), "camera.robot_signature");
  EXPECT_EQ(setError("camera.puck_signature", "8").field(), "camera.puck_signature");
}

}  // namespace
}  // namespace zt::desc
