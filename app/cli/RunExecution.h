#pragma once
// One simulated run of a loaded scene, as `weft run` does it and as each run of a sweep does
// it: the steps, the statistics rows, the export, the final figures. Front ends differ only in
// how they print the outcome.

#include "ProgressBar.h"
#include "SceneLoading.h"

#include <weft/AnimationExport.h>
#include <weft/Stats.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace weft::cli {

inline constexpr double kDefaultDuration = 2.0;    // simulated seconds
inline constexpr double kDefaultFrameRate = 30.0;  // exported frames per simulated second

// The steps that `duration` simulated seconds take at time step dt, as `--duration` counts
// them: a duration a whole number of steps long is that number, not one more.
long long stepsForDuration(double duration, double dt);
// The steps between two exported frames (or statistics rows) when none is given: a frame
// every 1/FPS simulated seconds, so that an export plays in real time.
long long defaultFrameInterval(double frameRate, double dt);

struct RunPlan {
    long long steps = 0;
    long long every = 1;
    int threads = 1;
    std::optional<std::filesystem::path> statsFile;
    std::optional<std::filesystem::path> exportPath;
    ExportOptions exportOptions;
    bool progress = false;  // a progress bar on a terminal
};

// What `weft run` prints at the end, all of it measured on the simulation's last state.
struct RunFigures {
    double time = 0;  // simulated seconds
    long long steps = 0;
    std::size_t particles = 0;
    std::size_t springs = 0;
    ClothStats stats;
    double potentialEnergy = 0;
    int frames = 0;  // exported frames, 0 without an export
};

struct RunOutcome {
    int exitCode = 0;     // kExitSuccess, kExitSimulationFailed or kExitBadInput
    std::string message;  // why it failed, without the "weft run: " prefix
    double wallSeconds = 0;
    RunFigures figures;  // valid when exitCode is kExitSuccess
};

// Checks the export path before the first step (a path that cannot take the export costs no
// simulation and leaves nothing behind): the writer, or nullptr and *message.
std::unique_ptr<AnimationWriter> prepareExport(const LoadedScene& loaded, const RunPlan& plan,
                                               std::string* message);

// Runs the plan on the loaded scene, writing the statistics and the export it asks for.
// `writer` is what prepareExport gave (nullptr without an export).
RunOutcome executeRun(LoadedScene& loaded, const Registry& registry, const RunPlan& plan,
                      std::unique_ptr<AnimationWriter> writer);

}  // namespace weft::cli
