// weft run: simulate a scene headless, export frames and statistics, print a summary.

#include "Arguments.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "RunExecution.h"
#include "SceneLoading.h"

#include <cstdio>
#include <iostream>

namespace weft::cli {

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

    RunPlan plan;
    plan.progress = !quiet;
    plan.exportOptions.withColliders = args.has("--with-colliders");
    try {
        const double dt = simulation.timeStep();
        if (const auto n = args.integer("--steps", 0, 1'000'000'000'000LL)) {
            plan.steps = *n;
        } else {
            plan.steps =
                stepsForDuration(args.real("--duration", 0.0, 1e9).value_or(kDefaultDuration), dt);
        }
        plan.exportOptions.frameRate =
            args.real("--frame-rate", 1e-3, 1e6).value_or(kDefaultFrameRate);
        plan.every = args.integer("--every", 1, 1'000'000'000LL)
                         .value_or(defaultFrameInterval(plan.exportOptions.frameRate, dt));
        plan.threads = static_cast<int>(args.integer("--threads", 1, 256).value_or(1));
    } catch (const UsageError& e) {
        std::cerr << "weft run: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (const auto path = args.value("--export")) plan.exportPath = *path;
    if (const auto path = args.value("--stats")) plan.statsFile = *path;

    std::string refusal;
    auto writer = prepareExport(*loaded, plan, &refusal);
    if (plan.exportPath && !writer) {
        std::cerr << "weft run: " << refusal << "\n";
        return kExitBadInput;
    }
    const RunOutcome outcome = executeRun(*loaded, *registry, plan, std::move(writer));
    if (outcome.exitCode != kExitSuccess) {
        std::cerr << "weft run: " << outcome.message << "\n";
        return outcome.exitCode;
    }

    const RunFigures& figures = outcome.figures;
    const double wall = outcome.wallSeconds;
    const double stepsPerSecond = wall > 0 ? double(figures.steps) / wall : 0.0;
    std::printf("%s: simulated %.4g s in %lld steps, wall %.3f s (%.0f steps/s), %zu particles, "
                "%zu springs, "
                "max strain %.4g, torn springs %zu%s\n",
                loaded->scene.name.c_str(), figures.time, figures.steps, wall, stepsPerSecond,
                figures.particles, figures.springs, figures.stats.maxStrain,
                figures.stats.tornSprings,
                plan.exportPath ? (", " + std::to_string(figures.frames) + " frames in " +
                                   plan.exportPath->string() + " (" +
                                   exportFormatName(exportFormatFor(*plan.exportPath)) + ")")
                                      .c_str()
                                : "");
    return kExitSuccess;
}

}  // namespace weft::cli
