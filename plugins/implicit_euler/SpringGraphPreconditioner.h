#pragma once
// A preconditioner for BlockSystem that fits cloth: the system's stiff part made isotropic,
//     P = M + sum over pairs e of w_e (e_i - e_j)(e_i - e_j)^T (x) I3,
// with w_e the trace of the pair's coupling block h D + h^2 K (h^2 k + h c for a spring: its
// stiffness along its own direction), factored by a sparse LDL^T (Eigen's SimplicialLDLT,
// AMD ordering) of one scalar matrix of the particles, the same for x, y and z.
//
// Block Jacobi leaves the conjugate gradient to carry the stiff springs' coupling across the
// cloth one neighbour per iteration: at k = 10^5 and h = 1/60 s it needs about a thousand
// iterations. P holds that coupling whole, so the stiff stretching modes (those that decide
// the strain) converge in the first few iterations; what it gets wrong is the springs'
// transverse directions, where the true matrix is nearly M, and those are the cheap, soft
// modes. P is the matrix of projective dynamics' global step (Liu et al. 2013, Bouaziz et
// al. 2014), used here only to precondition the exact linearised step.
//
// The weights barely change from step to step (the transverse term k (1 - L0 / l) is small
// for stretched springs and clamped at zero for compressed ones), so the pattern's analysis
// runs once per topology and pins, and the numeric factorisation again only when a weight or
// mass drifted past kRefactorDrift from the one factored. A rebuild costs about as much as a
// few dozen steps and is rare: once per scene in the bench.
//
// The solve is serial: a triangular solve on one thread gives the same bits whatever the
// thread count.

#include <weft/Types.h>

#include <Eigen/SparseCholesky>

#include <cstdint>
#include <vector>

namespace weft::implicit_euler {

class SpringGraphPreconditioner {
public:
    // A weight or mass that moved by more than this fraction from its factored value
    // starts a new numeric factorisation.
    static constexpr double kRefactorDrift = 0.25;
    // Pairs lighter than this fraction of the heaviest stay out of P: the softer springs
    // (shear and bending, a hundredth of the structural stiffness and less in the bench's
    // cloth) add two thirds of the factor's entries and take no iteration off the solve.
    static constexpr double kStiffFraction = 0.05;

    // The pairs' ends, their weights (>= 0), the particles' diagonal weights (masses) and
    // which particles are fixed (pins: their rows become identity, their edges drop out).
    // Refactors when needed; returns true when it did.
    bool update(const std::vector<std::uint32_t>& pairI, const std::vector<std::uint32_t>& pairJ,
                const std::vector<double>& weight, const std::vector<double>& diagonal,
                const std::vector<unsigned char>& fixed);

    // z = P^-1 r (z is 0 at fixed particles).
    void apply(const std::vector<Vec3d>& r, std::vector<Vec3d>& z) const;

    // Numeric factorisations so far (the bench and the tests read it).
    long factorisations() const { return factorisations_; }
    std::size_t factorNonZeros() const { return lower_.size(); }

private:
    bool samePattern(const std::vector<std::uint32_t>& pairI,
                     const std::vector<std::uint32_t>& pairJ,
                     const std::vector<unsigned char>& fixed) const;
    bool drifted(const std::vector<double>& weight, const std::vector<double>& diagonal) const;
    void factor(const std::vector<std::uint32_t>& pairI, const std::vector<std::uint32_t>& pairJ);

    using Matrix = Eigen::SparseMatrix<double>;
    Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
    bool analysed_ = false;
    // The analysed matrix's compressed structure: its columns' starts and its entries' rows.
    std::vector<int> analysedOuter_, analysedInner_;
    long factorisations_ = 0;
    // What was factored.
    std::vector<std::uint32_t> pairI_, pairJ_;
    std::vector<unsigned char> fixed_;
    std::vector<double> weight_, diagonal_;
    double heaviest_ = 0;  // the largest weight factored
    // The factor in the form the solve reads: the ordering, and L's strictly lower entries
    // by column (unit diagonal), and D.
    std::vector<int> order_;  // order_[k]: the particle at position k of the ordering
    std::vector<int> columnStart_, row_;
    std::vector<double> lower_, inverseD_;
    mutable std::vector<Vec3d> work_;
};

}  // namespace weft::implicit_euler
