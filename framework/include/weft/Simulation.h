#pragma once
// The step loop. One step of the integrator's dt runs `substeps` substeps of
// dt / substeps, each: the scene's tracks set to their values at the substep's end, forces and
// integration (the integrator), then constraints' project(), then the colliders. After the last
// substep the constraints' postStep() (tearing) runs. Scene events fire at the start of the first
// step whose start time has reached their `at`. advance() is a fixed-step accumulator: it runs as
// many whole steps as fit in the time given, carrying the remainder, so the physics does not depend
// on the caller's frame rate.

#include <weft/Cloth.h>
#include <weft/Scene.h>
#include <weft/SimulationSnapshot.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace weft {

// A step that failed: the cloth became non-finite, or a component threw. The message names
// the step, the component that ran last and, for a non-finite state, one offending particle.
// componentType() is the type of the component that failed, when one is to blame, so that a
// front end can name the plugin file it came from (Registry::originOf).
class SimulationError : public std::runtime_error {
public:
    explicit SimulationError(const std::string& message, std::string componentType = {})
        : std::runtime_error(message), componentType_(std::move(componentType)) {}
    const std::string& componentType() const { return componentType_; }

private:
    std::string componentType_;
};

class Simulation {
public:
    // Builds the cloth from scene.cloth and attaches every component (throws BuildError or
    // ParameterError). The scene must outlive the simulation.
    explicit Simulation(Scene& scene);

    Scene& scene() { return scene_; }
    const Scene& scene() const { return scene_; }
    Cloth& cloth() { return cloth_; }
    const Cloth& cloth() const { return cloth_; }

    double time() const { return time_; }
    std::int64_t steps() const { return steps_; }
    double timeStep() const;  // the integrator's dt

    // What the last build worked around (see buildCloth): warnings for the user, one
    // sentence each, naming the file. Empty for a cloth built exactly as described.
    const std::vector<std::string>& buildNotes() const { return notes_; }

    void setThreads(int threads) { threads_ = threads < 1 ? 1 : threads; }
    int threads() const { return threads_; }

    // Rebuilds the cloth from the scene's description and re-attaches the components:
    // after the cloth spec changed, or to start over.
    void rebuild();
    // Back to the initial cloth (kept from the last build), time 0, events re-armed.
    void reset();
    // Re-attaches the components to the current cloth: after one was added, replaced or
    // had a parameter that attach() reads changed.
    void reattach();

    // The whole state as it is now (SimulationSnapshot.h), sharing the parts that did not
    // change with `previous`, a snapshot of this simulation taken before (or null).
    SimulationSnapshot snapshot(const SimulationSnapshot* previous = nullptr) const;
    // Goes back (or forward) to a snapshot of this scene's simulation: the cloth, time, steps,
    // events and the state of each Stateful component found under the same name and type;
    // the tracks are set to the snapshot's time. The scene's parameters stay as they are.
    void restore(const SimulationSnapshot& snapshot);

    // One step of dt. Throws SimulationError when the state turns non-finite.
    void step();
    // Runs the whole steps that fit in `seconds` plus the carried remainder; returns how many.
    int advance(double seconds);

private:
    void fireEvents();
    // Scene::applyTracks, its failure (a value the parameter refuses) a SimulationError.
    void applyTracks(double time);
    void checkFinite(const char* phase, const Component* last);
    // cloth.x into substepStart_.
    void copyStartPositions();
    // Leaves room past the end of the particle arrays that the step's threads write.
    void keepRoomAfterParticleArrays();

    Scene& scene_;
    Cloth initial_;
    Cloth cloth_;
    double time_ = 0;
    double carried_ = 0;
    std::int64_t steps_ = 0;
    int threads_ = 1;
    std::vector<bool> fired_;
    std::vector<Vec3> substepStart_;  // StepContext::startPositions of the current substep
    std::vector<std::string> notes_;
};

}  // namespace weft
