#include <weft/ClothBuilder.h>
#include <weft/Parallel.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include "StepGuard.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <sstream>

namespace weft {

Simulation::Simulation(Scene& scene) : scene_(scene) { rebuild(); }

double Simulation::timeStep() const {
    return scene_.integrator ? scene_.integrator->timeStep() : 0.0;
}

namespace {

// A ParameterError that left `component`'s attach() without naming a component is that
// component's: the plugin author need not write its name. A plugin written before the error
// had fields starts its message with `NAME.PARAM: ` or `NAME: ` instead; that prefix becomes
// the fields and the message stays as it was.
ParameterError ownedBy(const ParameterError& error, const Component& component) {
    const std::string& name = component.name();
    if (!error.parameter().empty()) return ParameterError(name, error.parameter(), error.detail());
    const std::string& message = error.detail();
    if (message.compare(0, name.size() + 2, name + ": ") == 0)
        return ParameterError(name, "", message.substr(name.size() + 2));
    if (message.compare(0, name.size() + 1, name + ".") == 0) {
        const std::size_t start = name.size() + 1;
        const auto colon = message.find(": ", start);
        const std::string parameter =
            colon == std::string::npos ? "" : message.substr(start, colon - start);
        if (!parameter.empty() && parameter.find(' ') == std::string::npos)
            return ParameterError(name, parameter, message.substr(colon + 2));
    }
    return ParameterError(name, "", message);
}

// attach() for every component. Whatever a plugin throws, a BuildError aside, leaves as a
// ParameterError that names the component, so that front ends place it at the component in
// the scene file.
void attachAll(const Scene& scene, Cloth& cloth) {
    for (Component* c : scene.components()) {
        c->setSceneDirectory(scene.baseDirectory());
        try {
            c->attach(cloth);
        } catch (const ParameterError& e) {
            if (!e.component().empty()) throw;
            throw ownedBy(e, *c);
        } catch (const BuildError&) {
            throw;
        } catch (const std::exception& e) {
            throw ParameterError(c->name(), "",
                                 "attaching " + c->type() + " to the cloth failed: " + e.what());
        } catch (...) {
            throw ParameterError(c->name(), "",
                                 "attaching " + c->type() +
                                     " to the cloth threw an exception "
                                     "that is not a std::exception");
        }
    }
}

}  // namespace

void Simulation::rebuild() {
    std::vector<std::string> notes;
    Cloth built;
    scene_.applyTracks(0);
    try {
        built = buildCloth(scene_.cloth, scene_.baseDirectory(), &notes);
    } catch (const std::bad_alloc&) {
        throw BuildError("cloth", "cloth: not enough memory to build the cloth");
    }
    attachAll(scene_, built);
    notes_ = std::move(notes);
    initial_ = built;
    cloth_ = std::move(built);
    time_ = 0;
    carried_ = 0;
    steps_ = 0;
    fired_.assign(scene_.events.size(), false);
}

void Simulation::reset() {
    // Attach to a fresh copy first: a component that refuses this cloth leaves the
    // running state untouched.
    Cloth fresh = initial_;
    scene_.applyTracks(0);
    attachAll(scene_, fresh);
    cloth_ = std::move(fresh);
    time_ = 0;
    carried_ = 0;
    steps_ = 0;
    fired_.assign(scene_.events.size(), false);
}

void Simulation::reattach() {
    attachAll(scene_, cloth_);
    fired_.resize(scene_.events.size(), false);
}

void Simulation::fireEvents() {
    fired_.resize(scene_.events.size(), false);
    for (std::size_t e = 0; e < scene_.events.size(); ++e) {
        const SceneEvent& event = scene_.events[e];
        // A small tolerance: `at: 2.0` must fire at the step that starts at 2.0 even when
        // the accumulated time is 1.9999999.
        if (fired_[e] || time_ + 1e-9 < event.at) continue;
        fired_[e] = true;
        // An action that refuses (a vertex the cloth does not have) stops the run like any
        // other failure inside a step, with the step and the event named.
        std::ostringstream at;
        at.precision(9);
        at << event.at;
        const std::string what = detail::stepText(steps_, time_) + ": the event at " + at.str() +
                                 " s (" + event.component + "." + event.action + ") failed: ";
        // A failed event has not happened: it stays armed, so that stepping on meets it again
        // rather than skipping it silently.
        Component* target = scene_.find(event.component);
        if (!target) {
            fired_[e] = false;
            throw SimulationError(what + "no component '" + event.component + "'");
        }
        ActionContext context{cloth_, time_};
        try {
            target->invoke(event.action, context, event.args);
        } catch (const std::exception& error) {
            fired_[e] = false;
            throw SimulationError(what + error.what());
        } catch (...) {
            fired_[e] = false;
            throw SimulationError(what + "an exception that is not a std::exception");
        }
    }
}

void Simulation::applyTracks(double time) {
    try {
        scene_.applyTracks(time);
    } catch (const std::exception& error) {
        throw SimulationError(detail::stepText(steps_, time_) +
                              ": a track failed: " + error.what());
    }
}

void Simulation::checkFinite(const char* /*phase: what ran, now named from `last`*/,
                             const Component* last) {
    // Checked on the step's threads, each the particles it integrated; only a failure takes
    // the serial search that names the first offending particle.
    std::atomic<bool> finite{true};
    parallelFor(
        threads_, cloth_.particleCount(),
        [&](std::size_t begin, std::size_t end) {
            if (!isFiniteRange(cloth_, begin, end)) finite.store(false, std::memory_order_relaxed);
        },
        kParticleLoopGrain);
    std::string where;
    if (finite.load() || isFinite(cloth_, &where)) return;
    // Forces are checked as they are evaluated (StepContext::computeForces), so what is
    // left is the integrator and what ran after it in the substeps: all of it is named.
    std::string message = detail::stepText(steps_, time_) + ": the cloth became non-finite";
    if (last) message += " after " + detail::componentText(*last) + " (the last to run";
    const Integrator* integrator = scene_.integrator.get();
    if (last && integrator && last != integrator) {
        message += "; this step ran " + detail::componentText(*integrator);
        for (const auto& c : scene_.constraints)
            if (c->enabled()) message += ", " + detail::componentText(*c);
        for (const auto& c : scene_.colliders)
            if (c->enabled()) message += ", " + detail::componentText(*c);
    }
    if (last) message += ")";
    throw SimulationError(message + ": " + where);
}

void Simulation::copyStartPositions() {
    // On the step's threads, each the particles it works on through the step: a serial copy
    // would read every thread's positions into one core's cache, and each thread would then
    // have to take its lines back from there before writing them.
    const std::size_t n = cloth_.particleCount();
    substepStart_.resize(n);
    parallelFor(
        threads_, n,
        [&](std::size_t begin, std::size_t end) {
            std::copy(cloth_.x.begin() + std::ptrdiff_t(begin),
                      cloth_.x.begin() + std::ptrdiff_t(end),
                      substepStart_.begin() + std::ptrdiff_t(begin));
        },
        kParticleLoopGrain);
}

void Simulation::keepRoomAfterParticleArrays() {
    // The arrays are allocated one after the other, x, then v, then force: the thread of the
    // last part, streaming to the end of one, would have the hardware prefetcher read on into
    // the first lines of the next, which the first part's thread writes, and each such line
    // then has to come back to that thread's core. Unused capacity past each end (3 KB) gives
    // the prefetcher nothing of another thread's: two threads on drape-64 1.4 % faster when
    // the cores are far apart (a line's round trip 300-450 ns), one thread unchanged. A
    // reserve() keeps the contents; it reallocates only when the cloth has been replaced.
    constexpr std::size_t kRoom = 256;
    for (std::vector<Vec3>* a : {&cloth_.x, &cloth_.v, &cloth_.force})
        if (a->capacity() < a->size() + kRoom) a->reserve(a->size() + kRoom);
}

void Simulation::step() {
    keepRoomAfterParticleArrays();
    Integrator* integrator = scene_.integrator.get();
    if (!integrator) throw SimulationError("the scene has no integrator");
    fireEvents();

    std::vector<Force*> forces;
    std::vector<Collider*> colliders;
    std::vector<Constraint*> constraints;
    for (const auto& f : scene_.forces)
        if (f->enabled()) forces.push_back(f.get());
    for (const auto& c : scene_.colliders)
        if (c->enabled()) colliders.push_back(c.get());
    std::stable_partition(colliders.begin(), colliders.end(),
                          [](const Collider* c) { return !c->keepsClothApartFromItself(); });
    for (const auto& c : scene_.constraints)
        if (c->enabled()) constraints.push_back(c.get());

    const int substeps = std::max(1, integrator->substeps());
    const double dt = integrator->timeStep();
    StepContext context;
    context.dt = static_cast<Real>(dt / substeps);
    context.step = steps_;
    context.threads = threads_;
    context.forces = forces;
    context.colliders = colliders;
    context.constraints = constraints;

    // Every call into a component is guarded: an exception from a plugin becomes a
    // SimulationError naming the component and the step, never a crash of the front end.
    // The integrator may run the constraints and colliders inside its step (through the
    // context's guarded helpers); what it did not run in a substep runs after it.
    const Component* last = integrator;
    bool stateChecked = false;  // by the last substep's integrator, and written by none since
    for (int s = 0; s < substeps; ++s) {
        context.substep = s;
        context.time = time_ + dt * s / substeps;
        StepContext::Trace trace;
        context.trace = &trace;
        // Only colliders look at where a substep started (continuous collision detection):
        // without one, the copy would be a parallel loop, a fork and a join, for nothing.
        if (!colliders.empty()) {
            copyStartPositions();
            context.startPositions = substepStart_;
        }
        applyTracks(time_ + dt * (s + 1) / substeps);
        detail::runGuarded(*integrator, "step", steps_, context.time,
                           [&] { integrator->step(context, cloth_); });
        if (!trace.projected) context.projectConstraints(cloth_);
        if (!trace.resolved) context.resolveCollisions(cloth_);
        last = trace.last ? trace.last : integrator;
        stateChecked = trace.stateChecked;
    }
    context.trace = nullptr;
    context.startPositions = {};
    if (!stateChecked) checkFinite("step", last);
    context.time = time_;
    for (Constraint* c : constraints)
        detail::runGuarded(*c, "postStep", steps_, time_, [&] { c->postStep(context, cloth_); });
    ++steps_;
    time_ += dt;
}

int Simulation::advance(double seconds) {
    const double dt = timeStep();
    if (!(dt > 0) || !(seconds > 0)) return 0;
    carried_ += seconds;
    int taken = 0;
    while (carried_ + 1e-12 >= dt) {
        step();
        carried_ -= dt;
        ++taken;
    }
    return taken;
}

}  // namespace weft
