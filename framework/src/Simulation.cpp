#include <weft/ClothBuilder.h>
#include <weft/Parallel.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <atomic>
#include <cmath>

namespace weft {

Simulation::Simulation(Scene& scene) : scene_(scene) { rebuild(); }

double Simulation::timeStep() const { return scene_.integrator ? scene_.integrator->timeStep() : 0.0; }

void Simulation::rebuild() {
    Cloth built = buildCloth(scene_.cloth, scene_.baseDirectory());
    for (Component* c : scene_.components()) c->attach(built);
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
    for (Component* c : scene_.components()) c->attach(fresh);
    cloth_ = std::move(fresh);
    time_ = 0;
    carried_ = 0;
    steps_ = 0;
    fired_.assign(scene_.events.size(), false);
}

void Simulation::reattach() {
    for (Component* c : scene_.components()) c->attach(cloth_);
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
        Component* target = scene_.find(event.component);
        if (!target) throw ParameterError("event at " + std::to_string(event.at) + " s: no component '" + event.component + "'");
        ActionContext context{cloth_, time_};
        target->invoke(event.action, context, event.args);
    }
}

void Simulation::checkFinite(const char* phase, const Component* last) {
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
    std::string message = "step " + std::to_string(steps_) + " (t = " + std::to_string(time_) +
                          " s): the cloth became non-finite after " + phase;
    if (last) message += " " + last->name() + " (" + last->type() + ")";
    throw SimulationError(message + ": " + where);
}

void Simulation::step() {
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

    for (int s = 0; s < substeps; ++s) {
        context.substep = s;
        context.time = time_ + dt * s / substeps;
        integrator->step(context, cloth_);
        if (!integrator->resolvesConstraints()) {
            for (Constraint* c : constraints) c->project(context, cloth_);
            for (Collider* c : colliders) c->resolve(context, cloth_);
        }
    }
    checkFinite("integrator", integrator);
    context.time = time_;
    for (Constraint* c : constraints) c->postStep(context, cloth_);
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
