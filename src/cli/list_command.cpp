// `zumotwin list`: every world key with its type, unit, default and meaning.
#include <cstdio>

#include "cli/command.hpp"
#include "description/key_registry.hpp"

namespace zt::cli {

Command addListCommand(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("list", "Print every world key with its unit, default and meaning");
  return {cmd, [] {
            std::printf("%-38s %-7s %-8s %-26s %s\n", "key", "type", "unit", "default", "meaning");
            for (const auto& k : desc::worldKeys()) {
              std::printf("%-38s %-7s %-8s %-26s %s\n", k.key.c_str(), k.type.c_str(),
                          k.unit.c_str(), k.default_value.c_str(), k.meaning.c_str());
            }
            return 0;
          }};
}

}  // namespace zt::cli
