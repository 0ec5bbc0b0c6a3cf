// weft run: simulate a scene headless, export frames and statistics, print a summary.

#include "Arguments.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "ProgressBar.h"
#include "SceneLoading.h"
#include "StatsTable.h"

#include <weft/AnimationExport.h>
#include <weft/AnimationRecording.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>
#include <weft/StepFailureText.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace weft::cli {

namespace {

constexpr double kDefaultDuration = 2.0;    // simulated seconds
constexpr double kDefaultFrameRate = 30.0;  // exported frames per simulated second

}  // namespace

int runCommand(const std::vector<std::string>& rawArgs) {
    std::optional<Arguments> parsed;
    try {
        parsed.emplace(rawArgs,
                       std::set<std::string>{"--duration", "--steps", "--set", "--export",
                                             "--every", "--frame-rate", "--stats", "--threads",
                                             "--plugin-dir"},
                       std::set<std::string>{"--quiet", "--with-colliders"});
        if (parsed->positionals().size() != 1) throw UsageError("run takes one scene file");
        if (parsed->has("--duration") && parsed->has("--steps"))
            throw UsageError("give --duration or --steps, not both");
        if (parsed->has("--every") && !parsed->has("--export") && !parsed->has("--stats"))
            throw UsageError("--every goes with --export or --stats");
        for (const char* option : {"--frame-rate", "--with-colliders"})
            if (parsed->has(option) && !parsed->has("--export"))
                throw UsageError(std::string(option) + " goes with --export");
    } catch (const UsageError& e) {
        std::cerr << "weft run: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Arguments& args = *parsed;
    const bool quiet = args.has("--quiet");
    const std::string sceneFile = args.positionals().front();

    auto registry = loadRegistry(args.values("--plugin-dir"), quiet);
    auto loaded = loadRunnableScene(sceneFile, *registry, args.values("--set"));
    if (!loaded) return kExitBadInput;
    Simulation& simulation = *loaded->simulation;

    long long steps = 0;
    long long every = 1;
    int threads = 1;
    ExportOptions exportOptions;
    exportOptions.withColliders = args.has("--with-colliders");
    try {
        const double dt = simulation.timeStep();
        if (const auto n = args.integer("--steps", 0, 1'000'000'000'000LL)) {
            steps = *n;
        } else {
            const double duration = args.real("--duration", 0.0, 1e9).value_or(kDefaultDuration);
            steps = static_cast<long long>(std::ceil(duration / dt - 1e-9));
        }
        exportOptions.frameRate = args.real("--frame-rate", 1e-3, 1e6).value_or(kDefaultFrameRate);
        // By default a frame every 1/FPS simulated seconds: the export plays in real time.
        every = args.integer("--every", 1, 1'000'000'000LL)
                    .value_or(std::max(1LL, std::llround(1.0 / (exportOptions.frameRate * dt))));
        threads = static_cast<int>(args.integer("--threads", 1, 256).value_or(1));
    } catch (const UsageError& e) {
        std::cerr << "weft run: " << e.what() << "\n";
        return kExitBadInput;
    }
    simulation.setThreads(threads);

    const auto exportPath = args.value("--export");
    const auto statsFile = args.value("--stats");
    // Checked before the first step: a path that cannot take the export costs no simulation
    // and leaves nothing behind.
    std::unique_ptr<AnimationWriter> writer;
    if (exportPath) {
        exportOptions.texture = sceneTexture(loaded->scene);
        try {
            writer = makeAnimationWriter(*exportPath, exportOptions);
        } catch (const ExportError& e) {
            std::cerr << "weft run: " << e.what() << "\n";
            return kExitBadInput;
        }
    }

    StatsTable table;
    RecordingPlan plan;
    plan.steps = steps;
    plan.every = every;
    plan.withColliders = exportOptions.withColliders;
    RecordingCallbacks callbacks;
    if (statsFile) callbacks.frame = [&](int frame) { table.record(simulation, frame); };
    ProgressBar progress(!quiet);
    callbacks.progress = [&](long long s) {
        if ((s & 63) == 0 || s == steps)
            progress.update(double(s) / double(steps),
                            "t = " + std::to_string(simulation.time()).substr(0, 6) + " s, step " +
                                std::to_string(s) + "/" + std::to_string(steps) +
                                (s == steps && writer ? ", writing " + *exportPath : ""));
        return true;
    };
    const auto start = std::chrono::steady_clock::now();
    int exitCode = kExitSuccess;
    try {
        if (writer || statsFile) {
            recordAnimation(simulation, writer.get(), plan, callbacks);
        } else {
            for (long long s = 1; s <= steps; ++s) {
                simulation.step();
                callbacks.progress(s);
            }
        }
    } catch (const SimulationError& e) {
        progress.finish();
        std::cerr << "weft run: " << sceneFile
                  << ": simulation failed: " << stepFailureText(e, *registry) << "\n";
        exitCode = kExitSimulationFailed;
    } catch (const std::runtime_error& e) {  // an export that could not be written
        progress.finish();
        std::cerr << "weft run: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {  // anything else stops the run, never the process
        progress.finish();
        std::cerr << "weft run: " << sceneFile << ": simulation failed: " << e.what() << "\n";
        exitCode = kExitSimulationFailed;
    }
    progress.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    if (statsFile) {
        try {
            table.write(*statsFile);
        } catch (const std::runtime_error& e) {
            std::cerr << "weft run: " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    if (exitCode != kExitSuccess) return exitCode;

    const ClothStats stats = measure(simulation.cloth());
    const double stepsPerSecond = wall > 0 ? double(simulation.steps()) / wall : 0.0;
    std::printf("%s: simulated %.4g s in %lld steps, wall %.3f s (%.0f steps/s), %zu particles, "
                "%zu springs, "
                "max strain %.4g, torn springs %zu%s\n",
                loaded->scene.name.c_str(), simulation.time(),
                static_cast<long long>(simulation.steps()), wall, stepsPerSecond,
                simulation.cloth().particleCount(), simulation.cloth().springs.size(),
                stats.maxStrain, stats.tornSprings,
                writer ? (", " + std::to_string(writer->frames()) + " frames in " + *exportPath +
                          " (" + exportFormatName(exportFormatFor(*exportPath)) + ")")
                             .c_str()
                       : "");
    return kExitSuccess;
}

}  // namespace weft::cli
