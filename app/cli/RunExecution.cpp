#include "RunExecution.h"

#include "ExitCodes.h"
#include "StatsTable.h"

#include <weft/AnimationRecording.h>
#include <weft/FrameStats.h>
#include <weft/Simulation.h>
#include <weft/StepFailureText.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace weft::cli {

long long stepsForDuration(double duration, double dt) {
    return static_cast<long long>(std::ceil(duration / dt - 1e-9));
}

long long defaultFrameInterval(double frameRate, double dt) {
    return std::max(1LL, std::llround(1.0 / (frameRate * dt)));
}

std::unique_ptr<AnimationWriter> prepareExport(const LoadedScene& loaded, const RunPlan& plan,
                                               std::string* message) {
    if (!plan.exportPath) return nullptr;
    ExportOptions options = plan.exportOptions;
    options.texture = sceneTexture(loaded.scene);
    try {
        return makeAnimationWriter(*plan.exportPath, options);
    } catch (const ExportError& e) {
        *message = e.what();
        return nullptr;
    }
}

RunOutcome executeRun(LoadedScene& loaded, const Registry& registry, const RunPlan& plan,
                      std::unique_ptr<AnimationWriter> writer) {
    Simulation& simulation = *loaded.simulation;
    simulation.setThreads(plan.threads);
    const long long steps = plan.steps;

    StatsTable table;
    RecordingPlan recording;
    recording.steps = steps;
    recording.every = plan.every;
    recording.withColliders = plan.exportOptions.withColliders;
    RecordingCallbacks callbacks;
    if (plan.statsFile) callbacks.frame = [&](int frame) { table.record(simulation, frame); };
    ProgressBar progress(plan.progress);
    callbacks.progress = [&](long long s) {
        if ((s & 63) == 0 || s == steps)
            progress.update(double(s) / double(steps),
                            "t = " + std::to_string(simulation.time()).substr(0, 6) + " s, step " +
                                std::to_string(s) + "/" + std::to_string(steps) +
                                (s == steps && writer ? ", writing " + plan.exportPath->string()
                                                      : ""));
        return true;
    };
    RunOutcome outcome;
    const auto start = std::chrono::steady_clock::now();
    try {
        if (writer || plan.statsFile) {
            recordAnimation(simulation, writer.get(), recording, callbacks);
        } else {
            for (long long s = 1; s <= steps; ++s) {
                simulation.step();
                callbacks.progress(s);
            }
        }
    } catch (const SimulationError& e) {
        outcome.exitCode = kExitSimulationFailed;
        outcome.message =
            loaded.scene.file.string() + ": simulation failed: " + stepFailureText(e, registry);
    } catch (const std::runtime_error& e) {  // an export that could not be written
        progress.finish();
        outcome.exitCode = kExitBadInput;
        outcome.message = e.what();
        return outcome;
    } catch (const std::exception& e) {  // anything else stops the run, never the process
        outcome.exitCode = kExitSimulationFailed;
        outcome.message = loaded.scene.file.string() + ": simulation failed: " + e.what();
    }
    progress.finish();
    outcome.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // A failed run still writes the rows it measured: they show how it went wrong.
    if (plan.statsFile) {
        try {
            table.write(*plan.statsFile);
        } catch (const std::runtime_error& e) {
            outcome.exitCode = kExitBadInput;
            outcome.message = e.what();
            return outcome;
        }
    }
    if (outcome.exitCode != kExitSuccess) return outcome;

    RunFigures& figures = outcome.figures;
    figures.time = simulation.time();
    figures.steps = static_cast<long long>(simulation.steps());
    figures.particles = simulation.cloth().particleCount();
    figures.springs = simulation.cloth().springs.size();
    figures.stats = measure(simulation.cloth());
    figures.potentialEnergy = potentialEnergy(simulation);
    figures.frames = writer ? writer->frames() : 0;
    return outcome;
}

}  // namespace weft::cli
