// weft sweep: many runs of one scene with parameters varied (docs/sweeps.md). On this
// machine, --jobs processes at a time; or one command line per run (--commands); or a Slurm
// job array (--slurm); or the one run of an index (--index, what each process and each array
// task runs); or the summary of a folder of manifests (--collect).

#include "Arguments.h"
#include "ChildProcesses.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "ProgressBar.h"
#include "RunExecution.h"
#include "ShellQuote.h"
#include "SlurmScripts.h"
#include "SweepPlan.h"
#include "SweepRunOne.h"
#include "SweepSummary.h"

#include <weft/AtomicFile.h>
#include <weft/SceneIO.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <sys/stat.h>

namespace weft::cli {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

void printSweepError(const SweepError& e) {
    for (const Diagnostic& d : e.diagnostics()) std::cerr << d.toString() << "\n";
}

int reportTally(const SweepTally& tally, const fs::path& out, long long skipped) {
    std::cout << "weft sweep: " << tally.runs << " runs: " << tally.done << " done, "
              << tally.failed << " failed";
    if (tally.missing) std::cout << ", " << tally.missing << " without a manifest";
    if (skipped) std::cout << " (" << skipped << " done before, skipped)";
    std::cout << "; summary in " << (out / "summary.csv").string() << "\n";
    for (const std::string& failure : tally.failures) std::cout << "  failed: " << failure << "\n";
    return tally.failed || tally.missing ? kExitSimulationFailed : kExitSuccess;
}

int collect(const fs::path& out) {
    try {
        return reportTally(writeSummary(out), out, 0);
    } catch (const std::runtime_error& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
}

// The integrator's time step in a run: the run's own when it sets one, the scene's otherwise.
double runTimeStep(const Scene& scene, const SweepRun& run) {
    for (const SweepAssignment& a : run.assignments) {
        const auto dot = a.parameter.find('.');
        if (scene.find(a.parameter.substr(0, dot)) == scene.integrator.get() &&
            a.parameter.substr(dot + 1) == "dt")
            return std::get<double>(a.value);
    }
    return scene.integrator ? scene.integrator->timeStep() : 1.0;
}

void printCommands(const SweepPlan& plan, const Scene& scene, const fs::path& out,
                   const std::vector<std::string>& pluginDirs) {
    const std::string weft = shellQuote(currentExecutable().string());
    const SweepFile& file = plan.file;
    for (long long index = 0; index < plan.runCount; ++index) {
        const SweepRun run = plan.run(index);
        const fs::path runDir = absoluteNormal(out / runFolderName(index, plan.runCount));
        std::string line = "mkdir -p " + shellQuote(runDir.string()) + " && " + weft + " run " +
                           shellQuote(absoluteNormal(file.scene).string());
        if (file.steps)
            line += " --steps " + std::to_string(*file.steps);
        else
            line += " --duration " + valueText(file.duration.value_or(kDefaultDuration));
        for (const SweepAssignment& a : run.assignments)
            line += " --set " + shellQuote(a.parameter + "=" + valueText(a.value));
        const bool exports = !file.keep.exports.empty();
        if (file.keep.stats) line += " --stats " + shellQuote((runDir / "stats.csv").string());
        if (exports)
            line += " --export " + shellQuote((runDir / file.keep.exports.front().first).string()) +
                    " --frame-rate " + valueText(file.frameRate);
        if (file.keep.stats || exports)
            line +=
                " --every " +
                std::to_string(file.every.value_or(defaultFrameInterval(file.frameRate,
                                                                        runTimeStep(scene, run))));
        for (const std::string& dir : pluginDirs) line += " --plugin-dir " + shellQuote(dir);
        std::cout << line << " --threads 1 --quiet\n";
    }
}

int writeSlurm(const SweepPlan& plan, const fs::path& out, const Arguments& args) {
    SlurmOptions options;
    options.executable = currentExecutable();
    options.sweepFile = absoluteNormal(plan.file.file);
    options.out = absoluteNormal(out);
    options.runs = plan.runCount;
    options.partition = args.value("--partition");
    options.maxParallel = args.integer("--max-parallel", 1, 1'000'000);
    options.force = args.has("--force");
    for (const std::string& dir : args.values("--plugin-dir"))
        options.pluginDirs.push_back(absoluteNormal(dir).string());
    const fs::path arrayScript = options.out / "sweep.sbatch";
    const fs::path collectScript = options.out / "summary.sbatch";
    try {
        fs::create_directories(options.out / "logs");
        writeFileAtomically(arrayScript, slurmArrayScript(options));
        writeFileAtomically(collectScript, slurmCollectScript(options));
    } catch (const std::exception& e) {
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (!args.has("--submit")) {
        std::cout << "weft sweep: " << plan.runCount << " runs in " << arrayScript.string() << "\n"
                  << "submit them with: sbatch " << arrayScript.string() << "\n"
                  << "then the summary with: sbatch --dependency=afterany:JOB_ID "
                  << collectScript.string() << " (or weft sweep --collect " << options.out.string()
                  << ")\n";
        return kExitSuccess;
    }
    auto submit = [](const std::vector<std::string>& arguments) -> std::optional<std::string> {
        const auto result = runAndCapture("sbatch", arguments);
        if (!result) {
            std::cerr << "weft sweep: cannot run sbatch: " << std::strerror(errno) << "\n";
            return std::nullopt;
        }
        if (!result->ended.exited || result->ended.code != 0) {
            std::cerr << "weft sweep: sbatch failed (exit " << result->ended.code << ")\n";
            return std::nullopt;
        }
        // --parsable prints JOB_ID or JOB_ID;CLUSTER.
        std::string id = result->out.substr(0, result->out.find_first_of(";\n"));
        return id;
    };
    const auto arrayJob = submit({"--parsable", arrayScript.string()});
    if (!arrayJob) return kExitBadInput;
    const auto summaryJob =
        submit({"--parsable", "--dependency=afterany:" + *arrayJob, collectScript.string()});
    if (!summaryJob) return kExitBadInput;
    std::cout << "weft sweep: submitted job array " << *arrayJob << " (" << plan.runCount
              << " runs) and summary job " << *summaryJob << "; results in " << options.out.string()
              << "\n";
    return kExitSuccess;
}

int runLocally(const SweepPlan& plan, const fs::path& out, const Arguments& args, int jobs) {
    const fs::path sweepFolder = absoluteNormal(plan.file.file).parent_path();
    std::vector<long long> todo;
    long long skipped = 0;
    for (long long index = 0; index < plan.runCount; ++index) {
        const fs::path manifest = out / runFolderName(index, plan.runCount) / "manifest.json";
        if (args.has("--resume") && manifestSaysDone(manifest, plan.file.sha256, sweepFolder))
            ++skipped;
        else
            todo.push_back(index);
    }
    try {
        fs::create_directories(out / "logs");
    } catch (const fs::filesystem_error& e) {
        std::cerr << "weft sweep: " << out.string() << ": " << e.code().message() << "\n";
        return kExitBadInput;
    }
    const std::string executable = currentExecutable().string();
    std::vector<std::string> common{"--out", out.string(), "--quiet"};
    if (args.has("--force")) common.push_back("--force");
    for (const std::string& dir : args.values("--plugin-dir")) {
        common.push_back("--plugin-dir");
        common.push_back(dir);
    }
    ProgressBar progress(!args.has("--quiet"));
    std::map<pid_t, long long> running;
    std::size_t next = 0;
    long long finished = 0, failed = 0;
    auto show = [&] {
        progress.update(todo.empty() ? 1.0 : double(finished) / double(todo.size()),
                        std::to_string(finished) + "/" + std::to_string(todo.size()) + " runs, " +
                            std::to_string(failed) + " failed, " + std::to_string(running.size()) +
                            " running");
    };
    while (next < todo.size() || !running.empty()) {
        while (running.size() < std::size_t(jobs) && next < todo.size()) {
            const long long index = todo[next++];
            const std::string name = runFolderName(index, plan.runCount);
            fs::create_directories(out / name);
            // Only the run about to start writes this manifest: a crash leaves none.
            fs::remove(out / name / "manifest.json");
            std::vector<std::string> runArgs{"sweep", plan.file.file.string(), "--index",
                                             std::to_string(index)};
            runArgs.insert(runArgs.end(), common.begin(), common.end());
            const auto pid = startProcess(executable, runArgs, out / "logs" / (name + ".log"));
            if (!pid) {
                writeFileAtomically(out / name / "manifest.json",
                                    manifestJson(manifestOfLostRun(
                                        plan, index,
                                        std::string("could not start: ") + std::strerror(errno))));
                ++finished;
                ++failed;
                continue;
            }
            running[*pid] = index;
        }
        show();
        const auto ended = waitForChild();
        if (!ended) break;
        const auto found = running.find(ended->pid);
        if (found == running.end()) continue;
        const long long index = found->second;
        running.erase(found);
        ++finished;
        const std::string name = runFolderName(index, plan.runCount);
        const fs::path manifest = out / name / "manifest.json";
        if (!fs::exists(manifest)) {
            const std::string why =
                ended->exited
                    ? "the run exited with " + std::to_string(ended->code) + " without a manifest"
                    : std::string("the run was killed by signal ") + std::to_string(ended->code) +
                          " (" + strsignal(ended->code) + ")";
            writeFileAtomically(manifest, manifestJson(manifestOfLostRun(
                                              plan, index, why + "; see logs/" + name + ".log")));
        }
        if (!ended->exited || ended->code != 0) ++failed;
        show();
    }
    progress.finish();
    try {
        return reportTally(writeSummary(out), out, skipped);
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
        printCommands(*plan, scene, out, args.values("--plugin-dir"));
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
    if (args.has("--slurm")) return writeSlurm(*plan, out, args);
    const int jobs =
        static_cast<int>(args.integer("--jobs", 1, 4096).value_or(availableProcessors()));
    try {
        return runLocally(*plan, out, args, jobs);
    } catch (const std::exception& e) {  // a folder or a file the output folder refused
        std::cerr << "weft sweep: " << e.what() << "\n";
        return kExitBadInput;
    }
}

}  // namespace weft::cli
