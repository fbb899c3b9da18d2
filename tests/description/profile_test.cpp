#include "description/profile.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "description/key_registry.hpp"
#include "test_support.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;
using test::data;
using test::inputError;

const fs::path kMinimal = data("worlds/minimal.yaml");

fs::path writeProfile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("zt_profile_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::map<std::string, std::string> valuesOf(const WorldDescription& w) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : worldValues(w)) out[k] = v;
  return out;
}

// The keys whose values differ between two worlds.
std::map<std::string, std::string> changed(const WorldDescription& base,
                                           const WorldDescription& w) {
  const auto a = valuesOf(base);
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : valuesOf(w))
    if (a.at(k) != v) out[k] = v;
  return out;
}

TEST(Profile, ChangesExactlyTheKeysItNames) {
  const fs::path p = writeProfile("three.yaml",
                                  "robots.count: 3\n"
                                  "robots:\n  motor:\n    time_constant: 0.07\n"
                                  "physics: {rate: 600}\n");
  const WorldDescription w = loadWorld(kMinimal, loadProfile(p));
  const std::map<std::string, std::string> expected{
      {"robots.count", "3"}, {"robots.motor.time_constant", "0.07"}, {"physics.rate", "600.0"}};
  EXPECT_EQ(changed(loadWorld(kMinimal), w), expected);
}

TEST(Profile, NestedMapsAreFlattenedToDottedKeysInFileOrder) {
  const fs::path p =
      writeProfile("nested.yaml", "robots:\n  count: 2\n  motor: {time_constant: 0.05}\n");
  const std::vector<Override> o = loadProfile(p);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].key, "robots.count");
  EXPECT_EQ(o[0].value, "2");
  EXPECT_EQ(o[1].key, "robots.motor.time_constant");
  EXPECT_EQ(o[0].source, p.string());
}

TEST(Profile, AControllerParameterKeepsTheWorldsController) {
  const fs::path p = writeProfile("ctl.yaml", "robots: {controller: {turn_max: 2.5}}\n");
  const WorldDescription w = loadWorld(kMinimal, loadProfile(p));
  const std::map<std::string, std::string> c = changed(loadWorld(kMinimal), w);
  ASSERT_EQ(c.size(), 2u);  // the parameter, and the controller map that holds it
  EXPECT_EQ(c.at("robots.controller.turn_max"), "2.5");
  EXPECT_NE(c.at("robots.controller").find("turn_max: 2.5"), std::string::npos)
      << c.at("robots.controller");
}

TEST(Profile, SetAppliesAfterTheProfile) {
  const fs::path p = writeProfile("count.yaml", "robots.count: 3\n");
  std::vector<Override> o = loadProfile(p);
  o.push_back({"robots.count", "5"});
  EXPECT_EQ(loadWorld(kMinimal, o).robots.count, 5);
}

TEST(Profile, AnUnknownKeyIsAnErrorOfTheProfileFile) {
  const fs::path p = writeProfile("typo.yaml", "physics:\n  rat: 100\n");
  const InputError e = inputError([&] { loadWorld(kMinimal, loadProfile(p)); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.field(), "physics.rat");
}

TEST(Profile, ABadValueIsAnErrorOfTheProfileFile) {
  const fs::path p = writeProfile("negative.yaml", "pucks.count: -3\n");
  const InputError e = inputError([&] { loadWorld(kMinimal, loadProfile(p)); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.field(), "pucks.count");
}

TEST(Profile, AQuotedNumberStaysAString) {
  const fs::path p = writeProfile("quoted.yaml", "robots.count: \"3\"\n");
  const InputError e = inputError([&] { loadWorld(kMinimal, loadProfile(p)); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.field(), "robots.count");
}

TEST(Profile, AKeyGivenTwiceIsAnError) {
  const fs::path p = writeProfile("twice.yaml", "robots.count: 3\nrobots: {count: 4}\n");
  const InputError e = inputError([&] { loadProfile(p); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.field(), "robots.count");
}

TEST(Profile, AFileThatIsNotAMapIsAnError) {
  const fs::path p = writeProfile("list.yaml", "[1, 2]\n");
  EXPECT_EQ(inputError([&] { loadProfile(p); }).field(), "file");
  const InputError missing = inputError([&] { loadProfile("no/such/profile.yaml"); });
  EXPECT_EQ(missing.file(), "no/such/profile.yaml");
  EXPECT_EQ(missing.field(), "file");
}

// The minimal world with a `profile:` line: written beside the profile, naming the fixture URDFs.
fs::path worldNaming(const std::string& name, const std::string& profile_line) {
  const fs::path urdf = data("urdf");
  const fs::path w = writeProfile(name, profile_line + "arena: {tv: " + (urdf / "arena.urdf").string() +
                                            "}\nrobots: {urdf: " + (urdf / "robot.urdf").string() +
                                            "}\npucks: {urdf: " + (urdf / "puck.urdf").string() + "}\n");
  return w;
}

TEST(Profile, AWorldsProfileAppliesBeforeEveryOverride) {
  const fs::path p = writeProfile("world-profile.yaml", "robots.count: 3\npucks.count: 7\n");
  const fs::path w = worldNaming("with-profile.yaml", "profile: world-profile.yaml\n");
  const WorldDescription plain = loadWorld(w);
  EXPECT_EQ(plain.robots.count, 3);
  EXPECT_EQ(plain.pucks.count, 7);
  EXPECT_EQ(plain.profile, p.string());
  const fs::path q = writeProfile("cli-profile.yaml", "robots.count: 1\n");
  std::vector<Override> o = loadProfile(q);
  o.push_back({"pucks.count", "2"});
  const WorldDescription over = loadWorld(w, o);
  EXPECT_EQ(over.robots.count, 1);
  EXPECT_EQ(over.pucks.count, 2);
  EXPECT_EQ(over.profile, q.string());
}

TEST(Profile, AWorldNamingAMissingProfileIsAnErrorOfItsProfileKey) {
  const fs::path w = worldNaming("missing-profile.yaml", "profile: no-such-profile.yaml\n");
  const InputError e = inputError([&] { loadWorld(w); });
  EXPECT_EQ(e.file(), w.string());
  EXPECT_EQ(e.field(), "profile");
}

}  // namespace
}  // namespace zt::desc
