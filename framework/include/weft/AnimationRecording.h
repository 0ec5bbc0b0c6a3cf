#pragma once
// Simulating a stretch of time and handing every K-th step to an export (AnimationExport.h):
// what `weft run --export` and the editor's File > Export Animation both run, so that the
// same scene gives the same file from either.

#include <weft/AnimationExport.h>
#include <weft/Simulation.h>

#include <functional>
#include <memory>
#include <vector>

namespace weft {

// The surfaces of the scene's enabled colliders that draw one (the Drawable role), each named
// after its component; a name given twice gets a number ("sphere", "sphere_2").
std::vector<ColliderSurface> colliderSurfaces(const Simulation& simulation);

// The scene's `cloth.texture` resolved against its folder, or empty when it has none.
std::filesystem::path sceneTexture(const Scene& scene);

struct RecordingPlan {
    long long steps = 0;  // steps to simulate after frame 0
    long long every = 1;  // a frame every this many steps (frame 0 is the state before them)
    bool withColliders = false;
};

struct RecordingCallbacks {
    // After each frame, with its number (0, 1, ...).
    std::function<void(int frame)> frame;
    // After each step, with the steps done; false cancels the recording.
    std::function<bool(long long step)> progress;
};

// Runs the plan, giving each frame to `writer` (when not null), then finishes the writer.
// Returns false when `progress` cancelled: the writer is not finished, so that a file format
// leaves nothing behind. A SimulationError or a failed write propagates.
bool recordAnimation(Simulation& simulation, AnimationWriter* writer, const RecordingPlan& plan,
                     const RecordingCallbacks& callbacks = {});

// Hands frames simulated before to `writer` rather than simulating them: every `every`-th of
// `frames` (from the first), each restored into `simulation` (Simulation::restore), so that
// the colliders' surfaces are those of that moment, then finishes the writer. The editor's
// frame cache exports through it; a run kept step by step gives the file that
// recordAnimation would have written for it. `progress` is called with the frames done;
// false cancels (the writer is not finished). The simulation is left at the last frame
// written.
bool writeSnapshots(Simulation& simulation,
                    const std::vector<std::shared_ptr<const SimulationSnapshot>>& frames,
                    AnimationWriter& writer, long long every, bool withColliders,
                    const std::function<bool(long long done)>& progress = {});

}  // namespace weft
