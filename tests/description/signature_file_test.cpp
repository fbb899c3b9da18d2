#include "description/signature_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace zt::desc {
namespace {

using vision::Signature;

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("zt_sigfile_" + name);
}

std::filesystem::path writeText(const std::string& name, const std::string& text) {
  const auto path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

// Runs f, which must throw InputError; returns it.
template <class F>
InputError inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "", "");
}

TEST(SignatureFile, RoundTripsEveryFieldExactly) {
  const std::vector<Signature> sigs{Signature{1, 0.512345f, 0.61f, -0.0432f, 0.0301f, 3.0f},
                                    Signature{6, -0.7f, -0.2f, 0.1f, 0.123456789f, 2.5f}};
  const auto path = scratch("roundtrip.json");
  saveSignatures(path, sigs);
  const std::vector<Signature> back = loadSignatures(path);
  ASSERT_EQ(back.size(), sigs.size());
  for (std::size_t i = 0; i < sigs.size(); ++i) {
    EXPECT_EQ(back[i].id, sigs[i].id);
    EXPECT_EQ(back[i].u_min, sigs[i].u_min);
    EXPECT_EQ(back[i].u_max, sigs[i].u_max);
    EXPECT_EQ(back[i].v_min, sigs[i].v_min);
    EXPECT_EQ(back[i].v_max, sigs[i].v_max);
    EXPECT_EQ(back[i].range, sigs[i].range);
  }
}

TEST(SignatureFile, BrokenFileThrowsInputErrorNamingTheFile) {
  const auto path = writeText("broken.json", "{ \"signatures\": [ { \"id\": 1, ");
  const InputError e = inputError([&] { loadSignatures(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.field(), "file");
  EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
}

TEST(SignatureFile, MissingFieldIsNamedWithItsPath) {
  const auto path =
      writeText("missing.json",
                R"({"signatures": [{"id": 1, "u_min": 0.1, "u_max": 0.2, "v_min": 0, "v_max": 0.1},
                         {"id": 2, "u_max": 0.2, "v_min": 0, "v_max": 0.1}]})");
  const InputError e = inputError([&] { loadSignatures(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.field(), "signatures[1].u_min");
  EXPECT_EQ(e.expected(), "present");
}

TEST(SignatureFile, RangeIsOptionalAndDefaultsToThree) {
  const auto path = writeText(
      "norange.json",
      R"({"signatures": [{"id": 3, "u_min": 0.1, "u_max": 0.2, "v_min": 0, "v_max": 0.1}]})");
  const std::vector<Signature> sigs = loadSignatures(path);
  ASSERT_EQ(sigs.size(), 1u);
  EXPECT_EQ(sigs[0].id, 3);
  EXPECT_EQ(sigs[0].range, 3.0f);
}

TEST(SignatureFile, BadValuesAreRejectedWithTheirField) {
  const std::string ok = R"("u_min": 0.1, "u_max": 0.2, "v_min": 0, "v_max": 0.1)";
  struct Case {
    std::string text;
    std::string field;
  };
  const std::vector<Case> cases{
      {R"({"sigs": []})", "signatures"},
      {R"({"signatures": {}})", "signatures"},
      {R"([1, 2])", "json"},
      {R"({"signatures": [{"id": 8, )" + ok + "}]}", "signatures[0].id"},
      {R"({"signatures": [{"id": 1.5, )" + ok + "}]}", "signatures[0].id"},
      {R"({"signatures": [{"id": 1, )" + ok + R"(}, {"id": 1, )" + ok + "}]}", "signatures[1].id"},
      {R"({"signatures": [{"id": 1, "u_min": "red", "u_max": 0.2, "v_min": 0, "v_max": 0.1}]})",
       "signatures[0].u_min"},
      {R"({"signatures": [{"id": 1, "u_min": 0.3, "u_max": 0.2, "v_min": 0, "v_max": 0.1}]})",
       "signatures[0].u_max"},
      {R"({"signatures": [{"id": 1, )" + ok + R"(, "range": -1}]})", "signatures[0].range"},
      {R"({"signatures": [7]})", "signatures[0]"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto path = writeText("bad" + std::to_string(i) + ".json", cases[i].text);
    const InputError e = inputError([&] { loadSignatures(path); });
    EXPECT_EQ(e.file(), path.string()) << cases[i].text;
    EXPECT_EQ(e.field(), cases[i].field) << cases[i].text;
  }
}

TEST(SignatureFile, MissingFileThrowsInputError) {
  const auto path = scratch("does_not_exist.json");
  std::filesystem::remove(path);
  const InputError e = inputError([&] { loadSignatures(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.field(), "file");
}

}  // namespace
}  // namespace zt::desc
