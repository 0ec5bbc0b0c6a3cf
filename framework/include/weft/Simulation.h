#pragma once
// The step loop. One step of the integrator's dt runs `substeps` substeps of
// dt / substeps, each: forces and integration (the integrator), then constraints'
// project(), then the colliders. After the last substep the constraints' postStep()
// (tearing) runs. Scene events fire at the start of the first step whose start time has
// reached their `at`. advance() is a fixed-step accumulator: it runs as many whole steps
// as fit in the time given, carrying the remainder, so the physics does not depend on the
// caller's frame rate.

#include <weft/Cloth.h>
#include <weft/Scene.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft {

// A step that left the cloth non-finite. The message names the step, the component that
// ran last and one offending particle.
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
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

    // One step of dt. Throws SimulationError when the state turns non-finite.
    void step();
    // Runs the whole steps that fit in `seconds` plus the carried remainder; returns how many.
    int advance(double seconds);

private:
    void fireEvents();
    void checkFinite(const char* phase, const Component* last);

    Scene& scene_;
    Cloth initial_;
    Cloth cloth_;
    double time_ = 0;
    double carried_ = 0;
    std::int64_t steps_ = 0;
    int threads_ = 1;
    std::vector<bool> fired_;
};

}  // namespace weft
