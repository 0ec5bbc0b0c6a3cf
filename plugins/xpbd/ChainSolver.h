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

#include "SpringChains.h"

#include <weft/Types.h>

#include <cstddef>
#include <vector>

namespace weft::xpbd {

class ChainSolver {
public:
    static constexpr std::size_t L = SpringChains::kLanes;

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

private:
    std::size_t length_ = 0;
    // Rows of L entries are 16-byte vectors in the elimination: the allocator's alignment
    // (16 bytes for new) and whole rows keep them aligned.
    std::vector<Real> particle_[7];  // position x, y, z; motion x, y, z; 1/m
    std::vector<Real> spring_[7];    // direction x, y, z; lower, diagonal, upper, right side
};

}  // namespace weft::xpbd
