#pragma once
// The distance constraints of one batch of chains (SpringChains), solved lane by lane.
//
// All constraints of a chain are linearised together, as XPBD does for one constraint
// (Macklin et al. 2016, eq. 26, with Rayleigh damping):
//     ((1 + gamma) J W J^T + alpha~) dl = -C - alpha~ lambda - gamma J (x - x_prev),
// alpha~ = alpha / h^2, gamma = alpha beta / h. Spring k of a chain shares particle k + 1 with
// spring k + 1 only, so the system is tridiagonal, and it is diagonally dominant: the Thomas
// algorithm solves it without pivoting. The kLanes chains of a batch are solved side by
// side, entry k * kLanes + l being particle or spring k of lane l, so that the arithmetic
// runs over contiguous arrays that the compiler vectorises and the dependent divisions of
// the elimination overlap. Single precision, as the state: the dominance keeps every pivot
// at least alpha~, and a taut chain between two pins, the nearly singular case, is held
// straight by the tethers before it is solved.
//
// A split batch (SpringChains.h) is solved in two halves that meet at particle row `split`:
// rows 0 .. split - 1 and split .. length - 1 of the same system. Each half is assembled from
// its own particles (and the meeting one) and eliminated from its outer end towards the
// meeting particle: forwards for the first half, backwards for the second. That leaves, on
// the two rows beside the meeting particle, two equations in their two unknowns, coupled
// through the product of the directions of the two springs there; once both halves are
// eliminated, either half solves that pair alike (meet()), substitutes back towards its outer
// end and moves its own particles, the first half the meeting one too. The solution is the
// whole chain's, rounded differently; what the two steps share is kept in a Reduction.

#include "SpringChains.h"

#include <weft/Types.h>

#include <cstddef>
#include <vector>

namespace weft::xpbd {

class ChainSolver {
public:
    static constexpr std::size_t L = SpringChains::kLanes;

    // A half's eliminated rows, from its first row on: the springs' directions, and the
    // coefficient and right side left by the elimination (for the first half c' and d' of
    // Thomas's forward sweep, for the second the same of a backward sweep). On the row beside
    // the meeting particle the coefficient is the coupling's factor, the directions' product
    // still to apply.
    struct Reduction {
        Real* direction[3];
        Real* coefficient;
        Real* rhs;
    };

    // Sizes the arrays for a batch of `length` springs per lane; then fill position(),
    // motion() and inverseMass() for its (length + 1) * L particle entries.
    void begin(std::size_t length);
    Real* position(int axis) { return particle_[axis].data(); }
    Real* motion(int axis) { return particle_[3 + axis].data(); }  // x - x_prev
    Real* inverseMass() { return particle_[6].data(); }

    // Solves the batch given each spring entry's compliance (1/k, infinite for none),
    // damping (beta), rest length and multiplier, which it updates; h is the substep. On
    // return motion() holds each particle entry's displacement.
    void solve(const Real* compliance, const Real* damping, const Real* rest, Real* lambda, Real h);

    // The halves of a split batch, each after begin(its rows) and the filling of its particle
    // rows (the first half's rows 0 .. split, the second's split .. length); the constants'
    // pointers start at the half's first row.
    void eliminateFirst(const Real* compliance, const Real* damping, const Real* rest,
                        const Real* lambda, Real h, const Reduction& out);
    void eliminateSecond(const Real* compliance, const Real* damping, const Real* rest,
                         const Real* lambda, Real h, const Reduction& out);
    // Once both are eliminated, after begin(its rows) and the filling of its inverse masses:
    // updates the half's multipliers and leaves its particles' displacements in motion(), the
    // first half's rows 0 .. split, the second's 1 .. its length (its row 0 is the meeting
    // particle, which the first half moves). `first` and `second` start at the halves' first
    // rows, `lastOfFirst` at the first half's last.
    void substituteFirst(const Reduction& first, const Reduction& second, Real* lambda);
    void substituteSecond(const Reduction& lastOfFirst, const Reduction& second, Real* lambda);

private:
    // The spring rows on either side of the meeting particle, dl before and after it: the same
    // bits for either half.
    static void meet(const Reduction& lastOfFirst, const Reduction& second, Real* before,
                     Real* after);
    void assembleRows(const Real* compliance, const Real* damping, const Real* rest,
                      const Real* lambda, Real h);
    // The assembled spring rows, as the eliminations read them.
    struct Rows {
        const Real* n[3];  // directions
        const Real* lower;
        const Real* diagonal;
        const Real* upper;
        const Real* rhs;
    };
    Rows rows() const;
    // The assembled rows' directions into the half's Reduction, where the other half and the
    // substitution read them.
    void copyDirections(const Reduction& out) const;

    std::size_t length_ = 0;
    // Rows of L entries are 16-byte vectors in the elimination: the allocator's alignment
    // (16 bytes for new) and whole rows keep them aligned.
    std::vector<Real> particle_[7];  // position x, y, z; motion x, y, z; 1/m
    std::vector<Real> spring_[7];    // direction x, y, z; lower, diagonal, upper, right side
};

}  // namespace weft::xpbd
