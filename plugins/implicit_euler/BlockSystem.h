#pragma once
// The linear system of a linearised backward Euler step, (M - h df/dv - h^2 df/dx) dv = b,
// in 3 x 3 blocks, and its solution by the filtered, preconditioned conjugate gradient of
// Baraff and Witkin (1998).
//
// A row per particle: its diagonal block, and one off-diagonal block per force pair that
// touches it (ForceJacobian), gathered rather than scattered, so that a product with the
// matrix writes every particle from one thread in a fixed order. Dot products are summed in
// fixed chunks of particles, then chunk after chunk: every result is bit-identical for any
// thread count. Double precision: stiff springs at large steps give condition numbers of
// 10^6 and more.
//
// The filter: a pinned particle's velocity change is fixed at zero; its components are
// projected out of the residual and of every search direction, so the iteration works in
// the space of the free particles and meets the pins exactly at every step.

#include "SpringGraphPreconditioner.h"

#include <weft/ForceJacobian.h>
#include <weft/Types.h>

#include <cstdint>
#include <vector>

namespace weft::implicit_euler {

class BlockSystem {
public:
    using Mat3d = Eigen::Matrix3d;

    // The matrix M - h D - h^2 K for particle masses `mass`, with `fixed` particles (pins)
    // filtered out, from the forces' derivatives.
    void assemble(const ForceJacobian& jacobian, const std::vector<Real>& mass,
                  const std::vector<Real>& invMass, double h, int threads);

    // y = A x (filtered: zero at fixed particles).
    void multiply(const std::vector<Vec3d>& x, std::vector<Vec3d>& y, int threads) const;
    // y += h^2 K v: the right-hand side's term h (f + h K v) without the factor h.
    void addStiffnessTimes(const std::vector<Vec3>& v, std::vector<Vec3d>& y, double h2,
                           int threads) const;
    void addStiffnessTimes(const std::vector<Vec3d>& v, std::vector<Vec3d>& y, double h2,
                           int threads) const;

    struct Result {
        int iterations = 0;
        double residual = 0;  // |b - A x| / |b| at the end (0 for b = 0)
        bool converged = false;
    };
    // Solves A x = b from x = 0 until |r| <= tolerance |b| or maxIterations, preconditioned
    // by `graph` when given, otherwise by the inverses of the diagonal blocks (block Jacobi).
    // From 0, every iterate is a partial, damped step (each lowers the error's energy norm),
    // so a solve cut short by maxIterations stays stable; a guess from the last step does not
    // have that property.
    Result solve(const std::vector<Vec3d>& b, std::vector<Vec3d>& x, double tolerance,
                 int maxIterations, int threads, const SpringGraphPreconditioner* graph = nullptr);

    // Brings `graph` up to date with the assembled matrix: the pairs' ends, the traces of
    // their coupling blocks, the masses and the pins. True when it refactored.
    bool updateGraph(SpringGraphPreconditioner& graph, const std::vector<Real>& mass, int threads);

    std::size_t size() const { return diagonal_.size(); }

private:
    template <class Vector>
    void addStiffnessTimesOf(const std::vector<Vector>& v, std::vector<Vec3d>& y, double h2,
                             int threads) const;
    double dot(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b, int threads) const;

    const ForceJacobian* jacobian_ = nullptr;
    std::vector<Mat3d> diagonal_;       // per particle
    std::vector<Mat3d> inverse_;        // per particle: diagonal block inverse, 0 when fixed
    std::vector<unsigned char> fixed_;  // per particle
    std::vector<Mat3> coupling_;        // per pair: h D + h^2 K (its off-diagonal is minus it)
    // Pairs per particle, in increasing pair order: entries offsets_[p] .. offsets_[p + 1]
    // of p are the pairs pairOf_[e] and the particles other_[e] at their other ends.
    std::vector<std::uint32_t> offsets_, pairOf_, other_;
    // Conjugate gradient vectors, kept between steps.
    std::vector<Vec3d> r_, z_, d_, q_;
    mutable std::vector<double> partial_;
    // The preconditioner's inputs, kept between steps.
    std::vector<std::uint32_t> graphI_, graphJ_;
    std::vector<double> graphWeight_, graphMass_;
};

}  // namespace weft::implicit_euler
