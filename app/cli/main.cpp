// weft: the command line. `weft run`, `weft validate`, `weft plugins`, `weft bench`,
// `weft sweep`, `weft new-plugin`.

#include "Commands.h"
#include "ExitCodes.h"

#include <weft/Version.h>

#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage: weft <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENE.yaml [--duration S | --steps N] [--set NAME.PARAM=VALUE]...\n"
    "                 [--export DIR [--every K]] [--stats FILE.csv] [--threads T] [--quiet]\n"
    "                 simulate a scene headless and print a summary\n"
    "  validate SCENE.yaml   check a scene and list every error with file:line:column\n"
    "  plugins [--json]      list plugin files, their status, and every component type\n"
    "  bench [--sizes 32,64,128,256] [--cases drape,swing] [--integrators LIST]\n"
    "        [--scenes LIST] [--threads 1,2] [--seconds S] [--repeat R] [--presets DIR] [--quiet]\n"
    "                 time the standard scene drape-N with each integrator's preset, and\n"
    "                 the scenes of --scenes (names in scenes/ or YAML paths, NAME:SECONDS)\n"
    "  sweep SWEEP.yaml [--jobs J] [--out DIR] [--resume] [--force]\n"
    "                 [--commands | --slurm [--partition P] [--max-parallel M] [--submit]\n"
    "                  | --index K]\n"
    "  sweep --collect DIR\n"
    "                 run a scene many times with parameters varied (docs/sweeps.md): one\n"
    "                 folder per run with its scene and manifest.json, and DIR/summary.csv\n"
    "  new-plugin NAME --kind force|integrator|collider|constraint [DIR]\n"
    "                 write DIR/NAME (default ./NAME): a plugin project with one component\n"
    "                 of that kind and its test, to build against an installed Weft\n"
    "\n"
    "every command accepts --plugin-dir DIR (repeatable), searched before WEFT_PLUGIN_PATH\n"
    "and the standard plugin directory.\n"
    "\n"
    "exit codes: 0 success, 1 the simulation failed, 2 bad input\n";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kUsage;
        return weft::cli::kExitBadInput;
    }
    const std::string command = args.front();
    args.erase(args.begin());
    if (command == "run") return weft::cli::runCommand(args);
    if (command == "validate") return weft::cli::validateCommand(args);
    if (command == "plugins") return weft::cli::pluginsCommand(args);
    if (command == "bench") return weft::cli::benchCommand(args);
    if (command == "new-plugin") return weft::cli::newPluginCommand(args);
    if (command == "sweep") return weft::cli::sweepCommand(args);
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return weft::cli::kExitSuccess;
    }
    if (command == "--version") {
        std::cout << "weft " << WEFT_VERSION_STRING << "\n";
        return weft::cli::kExitSuccess;
    }
    std::cerr << "weft: unknown command '" << command << "'\n\n" << kUsage;
    return weft::cli::kExitBadInput;
}
