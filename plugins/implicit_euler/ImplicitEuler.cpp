#include "ImplicitEuler.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Parallel.h>
#include <weft/Roles.h>
#include <weft/SpringJacobians.h>
#include <weft/SpringSource.h>

#include <cmath>

namespace weft::implicit_euler {

namespace {

constexpr std::size_t kGrain = 2048;

}  // namespace

ImplicitEuler::ImplicitEuler() : Integrator(1.0 / 60.0, 0.1) {
    params()
        .enumeration("method", method_, {"backward_euler", "bdf2"}, Method::BackwardEuler)
        .group("Solver")
        .help("backward_euler damps every motion it cannot resolve and some it can; bdf2 "
              "(second order) keeps far more of a resolved swing at the same cost per step.");
    params()
        .enumeration("preconditioner", preconditioner_, {"spring_graph", "block_jacobi"},
                     Preconditioner::SpringGraph)
        .group("Solver")
        .help("spring_graph factors the springs' graph once and converges in a few iterations "
              "with stiff springs; block_jacobi is Baraff and Witkin's diagonal blocks.");
    params()
        .real("tolerance", tolerance_, 1e-4)
        .range(1e-12, 1.0)
        .group("Solver")
        .help("The conjugate gradient stops once the residual is this fraction of the right-hand "
              "side.");
    params()
        .integer("max_iterations", maxIterations_, 200)
        .range(1, 100000)
        .group("Solver")
        .help("Most conjugate gradient iterations per substep; a solve that stops there uses "
              "the velocity change it has.");
    params()
        .real("damping_rate", dampingRate_, 0.0)
        .range(0.0, 1e6)
        .unit("1/s")
        .group("Damping")
        .help("Velocities decay as exp(-damping_rate t) besides the method's own damping.");
}

void ImplicitEuler::attach(Cloth& cloth) {
    Integrator::attach(cloth);
    // A new or reset cloth has no past: BDF2 starts again with an Euler step.
    havePrevious_ = false;
}

void ImplicitEuler::step(const StepContext& context, Cloth& cloth) {
    context.computeForces(cloth);
    jacobian_.clear();
    jacobian_.definite = true;  // conjugate gradients need a definite system
    for (Force* force : context.forces) {
        if (force->addJacobians(context, cloth, jacobian_)) continue;
        // A spring source without derivatives of its own still gets the implicit treatment
        // its stiff springs need: the report's spring derivatives with its scales.
        if (const SpringSource* springs = roleOf<SpringSource>(*force))
            addSpringJacobians(cloth, springs->stiffnessScale(), springs->dampingScale(),
                               context.threads, jacobian_);
    }

    const double h = double(context.dt);
    const std::size_t n = cloth.particleCount();
    const bool bdf2 =
        method_ == Method::Bdf2 && havePrevious_ && previousH_ == h && previousX_.size() == n;
    // The system's step: h for Euler, 2h/3 for BDF2.
    const double b = bdf2 ? 2.0 * h / 3.0 : h;
    system_.assemble(jacobian_, cloth.mass, cloth.invMass, b, context.threads);
    const SpringGraphPreconditioner* graph = nullptr;
    if (preconditioner_ == Preconditioner::SpringGraph) {
        system_.updateGraph(graph_, cloth.mass, context.threads);
        graph = &graph_;
    }

    // Euler: b (f + b K v). BDF2: 1/3 M (v0 - v_-1) + b (f + b K (v0 + (x0 - x_-1) / 3b)).
    const Vec3d a = cloth.acceleration.cast<double>();
    rhs_.resize(n);
    if (bdf2) history_.resize(n);
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                const double m = double(cloth.mass[p]);
                rhs_[p] = b * (cloth.force[p].cast<double>() + m * a);
                if (!bdf2) continue;
                const Vec3d v0 = cloth.v[p].cast<double>();
                rhs_[p] += (m / 3.0) * (v0 - previousV_[p].cast<double>());
                history_[p] = v0 + (cloth.x[p] - previousX_[p]).cast<double>() / (3.0 * b);
            }
        },
        kGrain);
    if (bdf2)
        system_.addStiffnessTimes(history_, rhs_, b * b, context.threads);
    else
        system_.addStiffnessTimes(cloth.v, rhs_, b * b, context.threads);
    last_ = system_.solve(rhs_, dv_, tolerance_, maxIterations_, context.threads, graph);

    if (method_ == Method::Bdf2) {
        previousX_.resize(n);
        previousV_.resize(n);
        previousH_ = h;
    }
    // In double: exp(-r h) differs from 1 by less than float epsilon for small steps.
    const Real keep = static_cast<Real>(std::exp(-dampingRate_ * h));
    const Real br = static_cast<Real>(b);
    const bool keepHistory = method_ == Method::Bdf2;
    parallelFor(
        context.threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                const Vec3 x0 = cloth.x[p];
                // BDF2's x1 - x0 = (x0 - x_-1) / 3 + b v1; Euler's is h v1.
                const Vec3 carried =
                    bdf2 ? Vec3((x0 - previousX_[p]) / Real(3)) : Vec3(Vec3::Zero());
                if (keepHistory) {
                    previousX_[p] = x0;
                    previousV_[p] = cloth.v[p];
                }
                // A pinned particle has no motion of its own: pins move it in project().
                if (cloth.invMass[p] == Real(0)) {
                    cloth.v[p].setZero();
                    continue;
                }
                cloth.v[p] = (cloth.v[p] + dv_[p].cast<Real>()) * keep;
                cloth.x[p] = x0 + carried + br * cloth.v[p];
            }
        },
        kGrain);
    havePrevious_ = keepHistory;
}

}  // namespace weft::implicit_euler
