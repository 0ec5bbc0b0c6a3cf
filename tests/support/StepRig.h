#pragma once
// Forces and an integrator driven the way Simulation::step drives one substep, on a cloth
// assembled by hand: for plugin tests that need no scene.

#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>

#include <memory>
#include <string>
#include <vector>

namespace weft::test {

struct StepRig {
    Cloth cloth;
    std::vector<std::shared_ptr<Force>> forces;
    std::shared_ptr<Integrator> integrator;
    std::int64_t steps = 0;

    std::shared_ptr<Force> addForce(const std::string& type) {
        auto force =
            std::dynamic_pointer_cast<Force>(test::plugins().create(type, ComponentKind::Force));
        forces.push_back(force);
        return force;
    }
    void useIntegrator(const std::string& type, double dt) {
        integrator = std::dynamic_pointer_cast<Integrator>(
            test::plugins().create(type, ComponentKind::Integrator));
        integrator->params().set("dt", dt);
    }
    void step() {
        std::vector<Force*> list;
        for (const auto& f : forces) list.push_back(f.get());
        StepContext context;
        context.dt = Real(integrator->timeStep());
        context.time = double(steps) * integrator->timeStep();
        context.step = steps;
        context.forces = list;
        integrator->step(context, cloth);
        ++steps;
    }
};

}  // namespace weft::test
