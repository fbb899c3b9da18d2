// The one YAML file reader (detail/yaml_file.hpp).
#include "description/detail/yaml_file.hpp"

#include "core/error.hpp"
#include "description/detail/key_table.hpp"

namespace zt::desc::detail {
namespace {

void emit(YAML::Emitter& out, const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) {
    out << YAML::Null;
  } else if (n.IsScalar()) {
    if (n.Tag() == "!") {
      out << YAML::DoubleQuoted << n.Scalar();
    } else {
      out << n.Scalar();
    }
  } else if (n.IsSequence()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const YAML::Node& e : n) emit(out, e);
    out << YAML::EndSeq;
  } else {
    out << YAML::Flow << YAML::BeginMap;
    for (const auto& kv : n) {
      out << YAML::Key;
      emit(out, kv.first);
      out << YAML::Value;
      emit(out, kv.second);
    }
    out << YAML::EndMap;
  }
}

}  // namespace

YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what) {
  // An empty path has no name to report the error under (`zumotwin run ""`).
  if (file.empty()) throw InputError("command line", what, "a file path, got an empty one");
  // A folder opens as a stream on Linux and fails only when read, with an iostream error.
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file.string(), "file", "a readable YAML " + what + ", got a folder");
  }
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(file.string(), "file",
                     "a readable YAML " + what + " (yaml-cpp: cannot open the file)");
  } catch (const YAML::Exception& e) {
    throw InputError(file.string(), "file",
                     "a readable YAML " + what + " (" + oneLine(e.what()) + ")");
  }
}

std::string yamlText(const YAML::Node& node) {
  YAML::Emitter out;
  emit(out, node);
  return out.c_str();
}

}  // namespace zt::desc::detail
