#pragma once
// How a step reports a component that failed inside it: an exception thrown by a plugin's
// code, or a force that wrote a non-finite value. Both become a SimulationError that names
// the step (number and simulated time) and the component, so that a front end stops the run
// with a message instead of crashing or carrying NaN into its output.

#include <weft/Component.h>
#include <weft/Simulation.h>
#include <weft/Types.h>

#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

namespace weft::detail {

// "step 12 (t = 0.012 s)"
std::string stepText(std::int64_t step, double time);

// "force springs", "collider floor (plane)": the kind, the name, and the type when the
// scene gave the component a name of its own.
std::string componentText(const Component& component);

// The SimulationError for an exception that escaped `component` while it ran `call`
// ("addForces", "step", ...). Call from inside a catch block.
[[noreturn]] void rethrowAsStepFailure(const Component& component, const char* call,
                                       std::int64_t step, double time);

// Runs f(); any exception but a SimulationError becomes one naming the component and call.
template <class F>
void runGuarded(const Component& component, const char* call, std::int64_t step, double time,
                F&& f) {
    try {
        f();
    } catch (const SimulationError&) {
        throw;
    } catch (...) {
        rethrowAsStepFailure(component, call, step, time);
    }
}

// True when no component of values[begin, end) is NaN or infinite; a branch-free loop, cheap
// enough to run after every force evaluation.
bool allFinite(const std::vector<Vec3>& values, std::size_t begin, std::size_t end);
// The same over the whole array, split between `threads` as the step's particle loops are.
bool allFinite(const std::vector<Vec3>& values, int threads);
// The first element with a NaN or infinite component, if any.
std::optional<std::size_t> firstNonFinite(const std::vector<Vec3>& values);

// "(nan, 0, 1.5)"
std::string vectorText(const Vec3& value);

}  // namespace weft::detail
