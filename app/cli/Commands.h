#pragma once
// The subcommands of `weft`. Each takes the arguments after its name and returns an exit code.

#include <string>
#include <vector>

namespace weft::cli {

int runCommand(const std::vector<std::string>& args);
int validateCommand(const std::vector<std::string>& args);
int pluginsCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);
int newPluginCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);

}  // namespace weft::cli
