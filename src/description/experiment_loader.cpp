// worlds/experiments/*.yaml -> ExperimentDescription. The grid is validated against the world key
// table and by loading the base world once per value, so a typo fails before any run starts.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/yaml_file.hpp"
#include "description/experiment_description.hpp"
#include "description/profile.hpp"
#include "description/unknowns.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kReports{"robots", "lshape", "perturbation", "hardware", "masks"};
const std::set<std::string> kFields{"profile", "name",   "world",      "set",      "grid",
                                    "cross",   "trials", "seed",       "duration", "plots",
                                    "heatmap", "report", "description", "randomize"};

// A value as YAML text that parses back to the same node: scalars as written, lists and maps in
// flow style.
std::string yamlText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string scalarText(const YAML::Node& n, const std::string& file, const std::string& field,
                       const std::string& expected) {
  // !n first: IsScalar() of a key the map lacks throws yaml-cpp's InvalidNode.
  if (!n || !n.IsScalar() || n.Scalar().empty()) throw InputError(file, field, expected);
  return n.Scalar();
}

long long integer(const YAML::Node& n, const std::string& file, const std::string& field,
                  long long lo) {
  const std::string expected = "an integer >= " + std::to_string(lo);
  try {
    if (!n.IsScalar()) throw InputError(file, field, expected);
    const long long v = n.as<long long>();
    if (v < lo) throw InputError(file, field, expected + ", got " + n.Scalar());
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(file, field, expected + ", got " + n.Scalar());
  }
}

// A key as --set takes it: a world key, or a section holding keys (robots.controller).
void checkWorldKey(const std::string& key, const std::string& file, const std::string& field) {
  if (detail::findKeySpec(key) == nullptr && !detail::isSection(key)) {
    throw InputError(file, field, "a world key (see `zumotwin list`), got " + key);
  }
}

std::vector<Override> readFixed(const YAML::Node& n, const std::string& file) {
  std::vector<Override> out;
  if (!n) return out;
  if (!n.IsMap()) throw InputError(file, "set", "a map of world keys to values");
  for (const auto& kv : n) {
    const std::string key = detail::mapKey(kv.first, file, "set");
    checkWorldKey(key, file, "set." + key);
    out.push_back({key, yamlText(kv.second)});
  }
  return out;
}

std::vector<GridAxis> readGrid(const YAML::Node& n, const std::string& file) {
  std::vector<GridAxis> out;
  if (!n) return out;
  if (!n.IsMap()) throw InputError(file, "grid", "a map of world keys to lists of values");
  for (const auto& kv : n) {
    const std::string key = detail::mapKey(kv.first, file, "grid");
    const std::string field = "grid." + key;
    checkWorldKey(key, file, field);
    const YAML::Node values = kv.second;
    if (!values.IsSequence() || values.size() == 0) {
      throw InputError(file, field, "a non-empty list of values");
    }
    GridAxis axis{key, {}};
    for (const YAML::Node& v : values) axis.values.push_back(yamlText(v));
    out.push_back(std::move(axis));
  }
  return out;
}

bool isGridKey(const ExperimentDescription& e, const std::string& key) {
  return std::any_of(e.grid.begin(), e.grid.end(), [&](const GridAxis& a) { return a.key == key; });
}

// The centre of a one-at-a-time sweep: exactly the grid keys, each at one of its grid values (so
// the centre is a condition of every key's sweep).
std::vector<Override> readCross(const YAML::Node& n, const ExperimentDescription& e) {
  if (!n.IsMap() || e.grid.empty()) {
    throw InputError(e.file, "cross", "a map giving every grid key one of its grid values");
  }
  std::vector<Override> out;
  for (const GridAxis& axis : e.grid) {
    const std::string field = "cross." + axis.key;
    const YAML::Node v = n[axis.key];
    if (!v) throw InputError(e.file, field, "one of the grid values of " + axis.key + " (missing)");
    const std::string text = yamlText(v);
    if (std::find(axis.values.begin(), axis.values.end(), text) == axis.values.end()) {
      throw InputError(e.file, field, "one of the grid values of " + axis.key + ", got " + text);
    }
    out.push_back({axis.key, text});
  }
  for (const auto& kv : n) {
    const std::string key = detail::mapKey(kv.first, e.file, "cross");
    if (!isGridKey(e, key)) throw InputError(e.file, "cross." + key, "a grid key");
  }
  return out;
}

std::vector<std::string> readPlots(const YAML::Node& n, const std::string& file) {
  std::vector<std::string> out;
  if (!n) return out;
  if (!n.IsSequence()) throw InputError(file, "plots", "a list of metrics.csv column names");
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(scalarText(n[i], file, "plots[" + std::to_string(i) + "]", "a column name"));
  }
  return out;
}

HeatmapDef readHeatmap(const YAML::Node& n, const ExperimentDescription& e) {
  if (!n.IsMap()) throw InputError(e.file, "heatmap", "a map with x, y (grid keys) and metric");
  HeatmapDef h;
  h.x = scalarText(n["x"], e.file, "heatmap.x", "a grid key");
  h.y = scalarText(n["y"], e.file, "heatmap.y", "a grid key");
  h.metric = scalarText(n["metric"], e.file, "heatmap.metric", "a metrics.csv column name");
  for (const auto& [field, key] : {std::pair{"heatmap.x", h.x}, std::pair{"heatmap.y", h.y}}) {
    if (!isGridKey(e, key)) throw InputError(e.file, field, "one of the grid keys, got " + key);
  }
  return h;
}

std::vector<Override> baseOverrides(const ExperimentDescription& e) {
  std::vector<Override> out = e.profile_keys;
  out.insert(out.end(), e.fixed.begin(), e.fixed.end());
  if (e.duration) out.push_back({"trial.duration", detail::formatNumber(*e.duration)});
  return out;
}

// Loads the base world with every grid value in turn, so a bad value is reported as this file's.
void validateByLoading(const ExperimentDescription& e) {
  try {
    loadWorld(e.world, baseOverrides(e));
  } catch (const InputError& err) {
    if (!e.profile.empty() && err.file() == e.profile.string()) throw;  // names the profile's key
    throw InputError(e.file, err.file() == "--set" ? "set." + err.field() : "world",
                     err.expected() + " (" + err.file() + ": " + err.field() + ")");
  }
  for (const GridAxis& axis : e.grid) {
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      std::vector<Override> o = baseOverrides(e);
      o.push_back({axis.key, axis.values[i]});
      try {
        loadWorld(e.world, o);
      } catch (const InputError& err) {
        throw InputError(e.file, "grid." + axis.key + "[" + std::to_string(i) + "]",
                         err.expected() + " (" + err.field() + ")");
      }
    }
  }
}

// `randomize: all` or a list of register keys and groups; each name checked against the register.
void readRandomize(const YAML::Node& n, ExperimentDescription& e) {
  const std::string expected =
      "all, or a list of keys and groups of the register of unknowns "
      "(worlds/calibration/unknowns.yaml)";
  e.randomize = true;
  if (n.IsScalar() && n.Scalar() == "all") return;
  if (!n.IsSequence() || n.size() == 0) throw InputError(e.file, "randomize", expected);
  for (const YAML::Node& v : n) {
    if (!v.IsScalar()) throw InputError(e.file, "randomize", expected);
    e.randomize_names.push_back(v.Scalar());
  }
  try {
    selectUnknowns(loadUnknowns(defaultUnknownsFile()), e.randomize_names, "randomize");
  } catch (const InputError& err) {
    throw InputError(e.file, "randomize", err.field() + ": " + err.expected());
  }
}

}  // namespace

ExperimentDescription loadExperiment(const fs::path& file) {
  ExperimentDescription e;
  e.file = file.string();
  const YAML::Node root = detail::readYamlFile(file, "experiment file");
  if (!root.IsMap())
    throw InputError(e.file, "file", "a YAML map (world, grid, trials, seed, ...)");
  for (const auto& kv : root) {
    const std::string key = detail::mapKey(kv.first, e.file, "file");
    if (!kFields.count(key)) {
      throw InputError(e.file, key,
                       "one of name, world, profile, set, grid, cross, trials, seed, duration, "
                       "plots, heatmap, report, description, randomize");
    }
  }
  e.name = root["name"] ? scalarText(root["name"], e.file, "name", "a name") : file.stem().string();
  const std::string world =
      scalarText(root["world"], e.file, "world", "the path of the base world file");
  e.world = resolvePath(world, file);
  std::error_code ec;  // a name the system cannot look up (over 255 bytes) is no world file
  if (!fs::exists(e.world, ec))
    throw InputError(e.file, "world", "an existing world file, got " + world);
  if (root["profile"]) {
    const std::string profile =
        scalarText(root["profile"], e.file, "profile", "the path of a profile file");
    e.profile = resolvePath(profile, file);
    e.profile_keys = loadProfile(e.profile);
  }
  e.fixed = readFixed(root["set"], e.file);
  e.grid = readGrid(root["grid"], e.file);
  if (root["cross"]) e.cross = readCross(root["cross"], e);
  if (root["trials"]) e.trials = static_cast<int>(integer(root["trials"], e.file, "trials", 1));
  if (root["seed"]) e.seed = static_cast<std::uint64_t>(integer(root["seed"], e.file, "seed", 0));
  if (root["duration"]) {
    try {
      e.duration = root["duration"].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(e.file, "duration", "a number of seconds > 0");
    }
    if (!(*e.duration > 0)) throw InputError(e.file, "duration", "a number of seconds > 0");
  }
  e.plots = readPlots(root["plots"], e.file);
  if (root["heatmap"]) e.heatmap = readHeatmap(root["heatmap"], e);
  if (root["randomize"]) readRandomize(root["randomize"], e);
  if (root["report"]) {
    e.report = scalarText(root["report"], e.file, "report", "a study name");
    if (!kReports.count(e.report)) {
      throw InputError(e.file, "report",
                       "one of robots, lshape, perturbation, hardware, masks, got " + e.report);
    }
  }
  validateByLoading(e);
  return e;
}

}  // namespace zt::desc
