// weft sweep: many runs of one scene with parameters varied (docs/sweeps.md). On this
// machine, --jobs processes at a time; or one command line per run (--commands); or a Slurm
// job array (--slurm); or the one run of an index (--index, what each process and each array
// task runs); or the summary of a folder of manifests (--collect).

#include "Arguments.h"
#include "ChildProcesses.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "LocalSweep.h"
#include "PluginLoading.h"
#include "SlurmSubmission.h"
#include "SweepCommandLines.h"
#include "SweepPlan.h"
#include "SweepRunOne.h"
#include "SweepSummary.h"

#include <weft/SceneIO.h>

#include <iostream>

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

void printSweepError(const SweepError& e) {
    for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
}

int collect(const fs::path& out) {
    try {
        return reportTally(writeSummary(out), out, 0);
    } catch (const std::runtime_error& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace

int sweepCommand(const std::vector<std::string>& rawArgs) {
    std::optional<Arguments> parsed;
    try {
        parsed.emplace(rawArgs,
                       std::set<std::string>{"--jobs", "--out", "--index", "--partition",
                                             "--max-parallel", "--collect", "--plugin-dir"},
                       std::set<std::string>{"--resume", "--commands", "--slurm", "--submit",
                                             "--force", "--quiet"});
        const Arguments& a = *parsed;
        if (a.has("--collect")) {
            if (!a.positionals().empty()) throw UsageError("--collect DIR takes no sweep file");
        } else if (a.positionals().size() != 1) {
            throw UsageError("sweep takes one sweep file");
        }
        int modes = 0;
        for (const char* mode : {"--index", "--commands", "--slurm", "--collect"})
            modes += a.has(mode);
        if (modes > 1) throw UsageError("give one of --index, --commands, --slurm, --collect");
        for (const char* option : {"--partition", "--max-parallel", "--submit"})
            if (a.has(option) && !a.has("--slurm"))
                throw UsageError(std::string(option) + " goes with --slurm");
        if (a.has("--jobs") && modes) throw UsageError("--jobs is for a sweep run on this machine");
        if (a.has("--resume") && modes)
            throw UsageError("--resume is for a sweep run on this machine");
        a.integer("--jobs", 1, 4096);
        a.integer("--max-parallel", 1, 1'000'000);
    } catch (const UsageError& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Arguments& args = *parsed;
    if (const auto dir = args.value("--collect")) return collect(*dir);

    const fs::path sweepPath = args.positionals().front();
    auto registry = loadRegistry(args.values("--plugin-dir"), args.has("--quiet"));
    std::optional<SweepPlan> plan;
    Scene scene;
    try {
        SweepFile file = readSweepFile(sweepPath);
        try {
            scene = loadScene(file.scene, *registry);
        } catch (const SceneError& e) {
            std::cerr << Diagnostic{sweepPath.string(), file.scenePlace.line,
                                    file.scenePlace.column,
                                    "scene: the base scene cannot be loaded:"}
                             .toString()
                      << "\n";
            for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
            return kExitBadInput;
        }
        plan = planSweep(std::move(file), scene, args.has("--force"));
    } catch (const SweepError& e) {
        printSweepError(e);
        return kExitBadInput;
    }
    const fs::path out = args.value("--out").value_or(sweepPath.stem().string() + "_runs");

    if (args.has("--index")) {
        long long index = 0;
        try {
            index = *args.integer("--index", 0, plan->runCount - 1);
        } catch (const UsageError& e) {
            std::cerr << "weft sweep: " << e.what() << " (the sweep has " << plan->runCount
                      << " runs)\n";
            return kExitBadInput;
        }
        try {
            return runSweepIndex(*plan, scene, *registry, out, index);
        } catch (const std::exception& e) {
            std::cerr << "weft sweep: " << runFolderName(index, plan->runCount) << ": " << e.what()
                      << "\n";
            return kExitBadInput;
        }
    }
    if (args.has("--commands")) {
        printRunCommands(std::cout, *plan, scene, out, args.values("--plugin-dir"));
        return kExitSuccess;
    }
    // A folder that holds another sweep's runs would end up mixing two sweeps' results.
    const ManifestScan scan = scanManifests(out, plan->file.sha256);
    if (scan.foreignManifest) {
        std::cerr << *scan.foreignManifest
                  << ":1:1: the output folder holds another sweep's runs (this manifest names "
                     "another sweep file, or another version of this one); give another --out\n";
        return kExitBadInput;
    }
    if (args.has("--slurm")) return writeSlurmJobs(*plan, out, args);
    const int jobs =
        static_cast<int>(args.integer("--jobs", 1, 4096).value_or(availableProcessors()));
    try {
        return runSweepLocally(*plan, out, args, jobs);
    } catch (const std::exception& e) {  // a folder or a file the output folder refused
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace weft::cli
