#pragma once
// Extended position-based dynamics with small steps (Macklin, Müller, Chentanez 2016, "XPBD";
// Macklin et al. 2019, "Small Steps in Physics Simulation").
//
// Each substep of h = dt / substeps:
//  1. the forces other than `springs` are evaluated and positions predicted,
//     v += h (f / m + a), x* = x + h v;
//  2. `iterations` times: the tethers pull particles back within reach of the pins (see
//     Tethers.h), every spring of the cloth is satisfied as a distance constraint
//     C = |xj - xi| - L0 with compliance alpha = 1 / k and the spring's damping, a whole
//     chain of springs at a time (SpringChains.h, ChainSolver.h), then the constraints'
//     project() runs (pins move their particles, stretch limits), through the step
//     context's guarded StepContext::projectConstraints;
//  3. velocities follow from the positions, v = (x - x_prev) / h, times exp(-damping_rate h);
//  4. the colliders resolve contacts on the new positions and velocities (they need both:
//     their response sets velocities, which step 3 would otherwise overwrite), through
//     StepContext::resolveCollisions, so the Simulation does not run them again.
//
// The springs are constraints here, not forces: xpbd skips every force that takes the
// SpringSource role (the standard `springs`, or a third-party one) and applies its stiffness
// and damping scales to the constraints instead (a scene without an enabled spring source
// has no distance constraints).
//
// With compliance alpha = 1 / k a constraint acts as a spring of stiffness k whatever the
// step and the iteration count (a hanging chain settles at its springs' statics); its
// damping is XPBD's Rayleigh damping with beta = c, the spring's own damping. Tethers are
// not compliant: with them on, a cloth cannot stretch away from its pins at all, which is
// what stiff cloth needs and what a soft one (or one meant to tear apart between pin
// groups) does not; turn them off there.
//
// Every loop writes each particle from one thread in a fixed order (chains of one group
// share no particle, tethers move only their own particle, the halves of a split chain move
// disjoint particles after both are eliminated): the result is the same for any thread count.
// One iteration is one parallel job (weft::parallelPhases) whose phases are the prediction,
// the tethers and the chains' groups; the loops over particles are cut where the chains'
// regions are (SpringChains.h), so that two threads each keep one half of the cloth in their
// caches through the whole substep.

#include "ChainSolver.h"
#include "ChainSweep.h"
#include "SpringChains.h"
#include "Tethers.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/ForceJacobian.h>
#include <weft/Integrator.h>
#include <weft/Parallel.h>

#include <cstdint>
#include <vector>

namespace weft::xpbd {

class Xpbd final : public Integrator {
public:
    Xpbd();

    void attach(Cloth& cloth) override;
    void step(const StepContext& context, Cloth& cloth) override;

private:
    // Rebuilds the chains when the springs' topology changed, and gathers their constants
    // when those or the scales changed (checked when checkValues is set).
    void prepare(const Cloth& cloth, double stiffnessScale, double dampingScale, bool checkValues,
                 int threads);
    // Whether the springs' constants are those the constraints were made from.
    bool sameSources(const SpringArrays& springs, int threads) const;
    // One iteration over the cloth, as one parallel sweep (weft::parallelPhases): the
    // prediction (first iteration only), the tethers, then the chains group after group
    // (ChainSweep.h), then, when `velocities` is set, the velocities from the substep's
    // motion (velocitiesRange).
    void sweep(const StepContext& context, Cloth& cloth, bool predict, bool velocities);
    void velocitiesRange(Real h, Cloth& cloth, std::size_t begin, std::size_t end) const;
    void predictRange(Real h, Cloth& cloth, std::size_t begin, std::size_t end);
    // Each particle's df_p/dv_p from the forces that give their derivatives (air drag: -c I),
    // which the prediction takes implicitly: a drag of any strength then slows a particle
    // without reversing it, where the explicit step v += h w f overshoots once h w c > 2
    // and the cloth turns chaotic.
    void gatherOwnVelocityDerivatives(const StepContext& context, const Cloth& cloth);

    bool useTethers_ = true;
    int iterations_ = 1;
    double dampingRate_ = 0;

    SpringChains chains_;
    ChainSweep sweep_;
    std::size_t particleChunk_ = 1024;  // of the loops over particles
    Tethers tethers_;
    // The topology the chains were built for, to notice tearing or a new cloth.
    std::uint64_t builtFor_ = 0;
    std::size_t builtParticles_ = 0, builtSprings_ = 0;
    // The spring constants and scales the per-entry values were made from.
    std::vector<Real> restSource_, stiffnessSource_, dampingSource_;
    double stiffnessScale_ = 1, dampingScale_ = 1;

    // Per entry of the chains' batches (SpringChains::springs()).
    std::vector<Real> rest_, compliance_, damping_, lambda_;
    std::vector<Vec3> previous_;  // positions at the start of the substep
    std::vector<Force*> forces_;  // the forces applied as forces (all but spring sources)
    ForceJacobian jacobian_;
    std::vector<Mat3> ownVelocityDerivative_;  // per particle; empty when no force gives one
    // The sweep's phases, and what each is (Predict projects the tethers too; Tethers alone
    // is an iteration after the first).
    struct Stage {
        enum Kind { Predict, Tethers, FirstPhase, SecondPhase, Velocities } kind;
        std::size_t group = 0;
    };
    std::vector<Phase> phases_;
    std::vector<Stage> stages_;
};

}  // namespace weft::xpbd
