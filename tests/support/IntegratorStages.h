#pragma once
// Which stages of a substep an integrator runs itself (StepContext::projectConstraints,
// resolveCollisions), seen from one substep of a cloth of one free particle.

#include <weft/Cloth.h>
#include <weft/Integrator.h>
#include <weft/StepContext.h>

namespace weft::test {

inline StepContext::Trace stagesRunBy(Integrator& integrator) {
    Cloth cloth;
    cloth.addParticle(Vec3::Zero(), 1);
    integrator.attach(cloth);
    StepContext context;
    context.dt = Real(integrator.timeStep() / integrator.substeps());
    StepContext::Trace trace;
    context.trace = &trace;
    integrator.step(context, cloth);
    return trace;
}

}  // namespace weft::test
