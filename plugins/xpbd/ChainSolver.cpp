#include "ChainSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::xpbd {

namespace {

constexpr std::size_t L = ChainSolver::L;
constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

// The system's rows, one per spring entry. Restrict-qualified parameters (rather than
// locals) are what lets GCC vectorise this loop.
void assemble(std::size_t springs, const Real* __restrict px, const Real* __restrict py,
              const Real* __restrict pz, const Real* __restrict mx, const Real* __restrict my,
              const Real* __restrict mz, const Real* __restrict w,
              const Real* __restrict compliance, const Real* __restrict damping,
              const Real* __restrict rest, const Real* __restrict lambda, Real* __restrict nx,
              Real* __restrict ny, Real* __restrict nz, Real* __restrict lower,
              Real* __restrict diagonal, Real* __restrict upper, Real* __restrict rhs, Real invH) {
    const Real invH2 = invH * invH;
    for (std::size_t e = 0; e < springs; ++e) {
        const Real dx = px[e + L] - px[e], dy = py[e + L] - py[e], dz = pz[e + L] - pz[e];
        const Real length = std::sqrt(dx * dx + dy * dy + dz * dz);
        const Real wSum = w[e] + w[e + L];
        // Padding, no direction, both ends pinned or no stiffness: the row keeps dl = 0.
        const bool active = (length > 0) & (wSum > 0) & (compliance[e] < kInfinity);
        const Real inverse = Real(1) / (active ? length : Real(1));
        const Real ux = active ? dx * inverse : Real(0);
        const Real uy = active ? dy * inverse : Real(0);
        const Real uz = active ? dz * inverse : Real(0);
        nx[e] = ux;
        ny[e] = uy;
        nz[e] = uz;
        const Real alpha = active ? compliance[e] : Real(0);
        const Real alphaTilde = alpha * invH2;
        const Real gamma = alpha * damping[e] * invH;
        const Real rate =
            ux * (mx[e + L] - mx[e]) + uy * (my[e + L] - my[e]) + uz * (mz[e + L] - mz[e]);
        const Real scale = Real(1) + gamma;
        diagonal[e] = active ? scale * wSum + alphaTilde : Real(1);
        // The off-diagonal entries -(1 + gamma) w n_k . n_(k-+1) of the shared particles; the
        // dot products follow once every direction is known.
        lower[e] = -scale * w[e];
        upper[e] = -scale * w[e + L];
        const Real residual = -(length - rest[e]) - alphaTilde * lambda[e] - gamma * rate;
        rhs[e] = active ? residual : Real(0);
    }
}

// The L lanes of one row as one vector (GCC and Clang vector extensions; may_alias because
// the rows live in Real arrays). Operations act lane by lane.
using Row = Real __attribute__((vector_size(L * sizeof(Real)), may_alias));
static_assert(L * sizeof(Real) == 16, "a row of lanes is one 16-byte vector");

// Thomas, the L lanes side by side: eliminates below the diagonal (upper becomes c', rhs
// becomes d'), then substitutes back; on return rhs holds the solution.
void eliminate(std::size_t m, const Real* lowerEntries, const Real* diagonalEntries,
               Real* upperEntries, Real* rhsEntries) {
    const Row* lower = reinterpret_cast<const Row*>(lowerEntries);
    const Row* diagonal = reinterpret_cast<const Row*>(diagonalEntries);
    Row* upper = reinterpret_cast<Row*>(upperEntries);
    Row* rhs = reinterpret_cast<Row*>(rhsEntries);
    const Row one = {1, 1, 1, 1};
    Row inverse = one / diagonal[0];
    Row c = upper[0] * inverse, d = rhs[0] * inverse;
    upper[0] = c;
    rhs[0] = d;
    for (std::size_t k = 1; k < m; ++k) {
        inverse = one / (diagonal[k] - lower[k] * c);
        c = upper[k] * inverse;
        d = (rhs[k] - lower[k] * d) * inverse;
        upper[k] = c;
        rhs[k] = d;
    }
    for (std::size_t k = m - 1; k-- > 0;) {
        d = rhs[k] - upper[k] * d;
        rhs[k] = d;
    }
}

// One axis of the displacements dx_k = w_k (n_(k-1) dl_(k-1) - n_k dl_k).
void displace(std::size_t m, const Real* __restrict w, const Real* __restrict n,
              const Real* __restrict dl, Real* __restrict out) {
    const std::size_t springs = m * L;
    for (std::size_t e = 0; e < L; ++e) out[e] = -w[e] * (dl[e] * n[e]);
    for (std::size_t e = L; e < springs; ++e) out[e] = w[e] * (dl[e - L] * n[e - L] - dl[e] * n[e]);
    for (std::size_t e = springs; e < springs + L; ++e) out[e] = w[e] * (dl[e - L] * n[e - L]);
}

}  // namespace

void ChainSolver::begin(std::size_t length) {
    length_ = length;
    for (std::vector<Real>& a : particle_)
        if (a.size() < (length + 1) * L) a.resize((length + 1) * L);
    for (std::vector<Real>& a : spring_)
        if (a.size() < length * L) a.resize(length * L);
}

void ChainSolver::assembleRows(const Real* compliance, const Real* damping, const Real* rest,
                               const Real* lambda, Real h) {
    const std::size_t springs = length_ * L;
    assemble(springs, particle_[0].data(), particle_[1].data(), particle_[2].data(),
             particle_[3].data(), particle_[4].data(), particle_[5].data(), particle_[6].data(),
             compliance, damping, rest, lambda, spring_[0].data(), spring_[1].data(),
             spring_[2].data(), spring_[3].data(), spring_[4].data(), spring_[5].data(),
             spring_[6].data(), Real(1) / h);
}

void ChainSolver::solve(const Real* compliance, const Real* damping, const Real* rest, Real* lambda,
                        Real h) {
    const std::size_t m = length_;
    const std::size_t springs = m * L;
    Real* mx = particle_[3].data();
    Real* my = particle_[4].data();
    Real* mz = particle_[5].data();
    const Real* w = particle_[6].data();
    Real* nx = spring_[0].data();
    Real* ny = spring_[1].data();
    Real* nz = spring_[2].data();
    Real* lower = spring_[3].data();
    Real* diagonal = spring_[4].data();
    Real* upper = spring_[5].data();
    Real* rhs = spring_[6].data();

    assembleRows(compliance, damping, rest, lambda, h);
    for (std::size_t e = 0; e < L; ++e) lower[e] = 0;
    for (std::size_t e = L; e < springs; ++e)
        lower[e] *= nx[e] * nx[e - L] + ny[e] * ny[e - L] + nz[e] * nz[e - L];
    for (std::size_t e = 0; e + L < springs; ++e)
        upper[e] *= nx[e] * nx[e + L] + ny[e] * ny[e + L] + nz[e] * nz[e + L];
    for (std::size_t e = springs - L; e < springs; ++e) upper[e] = 0;
    eliminate(m, lower, diagonal, upper, rhs);
    for (std::size_t e = 0; e < springs; ++e) lambda[e] += rhs[e];
    displace(m, w, nx, rhs, mx);
    displace(m, w, ny, rhs, my);
    displace(m, w, nz, rhs, mz);
}

namespace {

Row& row(Real* entries, std::size_t k) { return reinterpret_cast<Row*>(entries)[k]; }
Row row(const Real* entries, std::size_t k) { return reinterpret_cast<const Row*>(entries)[k]; }

// Row k's directions' product with row j's, lane by lane.
Row product(const Real* const n[3], std::size_t k, const Real* const m[3], std::size_t j) {
    return row(n[0], k) * row(m[0], j) + row(n[1], k) * row(m[1], j) + row(n[2], k) * row(m[2], j);
}

}  // namespace

ChainSolver::Rows ChainSolver::rows() const {
    return {{spring_[0].data(), spring_[1].data(), spring_[2].data()},
            spring_[3].data(),
            spring_[4].data(),
            spring_[5].data(),
            spring_[6].data()};
}

void ChainSolver::copyDirections(const Reduction& out) const {
    for (int a = 0; a < 3; ++a) std::copy_n(spring_[a].data(), length_ * L, out.direction[a]);
}

void ChainSolver::eliminateFirst(const Real* compliance, const Real* damping, const Real* rest,
                                 const Real* lambda, Real h, const Reduction& out) {
    const std::size_t m = length_;
    assembleRows(compliance, damping, rest, lambda, h);
    copyDirections(out);
    const Rows r = rows();
    const Row one = {1, 1, 1, 1};
    // Thomas forwards, as solve() does, up to the row before the meeting particle, whose
    // coupling to the second half keeps its factor.
    Row c = {0, 0, 0, 0}, d = {0, 0, 0, 0};
    for (std::size_t k = 0; k < m; ++k) {
        const Row l = k == 0 ? Row{0, 0, 0, 0} : row(r.lower, k) * product(r.n, k, r.n, k - 1);
        const Row inverse = one / (row(r.diagonal, k) - l * c);
        const Row u = k + 1 < m ? row(r.upper, k) * product(r.n, k, r.n, k + 1) : row(r.upper, k);
        c = u * inverse;
        d = (row(r.rhs, k) - l * d) * inverse;
        row(out.coefficient, k) = c;
        row(out.rhs, k) = d;
    }
}

void ChainSolver::eliminateSecond(const Real* compliance, const Real* damping, const Real* rest,
                                  const Real* lambda, Real h, const Reduction& out) {
    const std::size_t m = length_;
    assembleRows(compliance, damping, rest, lambda, h);
    copyDirections(out);
    const Rows r = rows();
    const Row one = {1, 1, 1, 1};
    // Thomas backwards, from the outer end to the row after the meeting particle, whose
    // coupling to the first half keeps its factor.
    Row e = {0, 0, 0, 0}, f = {0, 0, 0, 0};
    for (std::size_t k = m; k-- > 0;) {
        const Row u = k + 1 < m ? row(r.upper, k) * product(r.n, k, r.n, k + 1) : Row{0, 0, 0, 0};
        const Row inverse = one / (row(r.diagonal, k) - u * e);
        const Row l = k > 0 ? row(r.lower, k) * product(r.n, k, r.n, k - 1) : row(r.lower, k);
        e = l * inverse;
        f = (row(r.rhs, k) - u * f) * inverse;
        row(out.coefficient, k) = e;
        row(out.rhs, k) = f;
    }
}

void ChainSolver::meet(const Reduction& lastOfFirst, const Reduction& second, Real* before,
                       Real* after) {
    // The first half's last row and the second's first row, in their unknowns b and a:
    // b + (c' n.n') a = d' and a + (e' n.n') b = f'.
    const Row one = {1, 1, 1, 1};
    const Row coupling = product(lastOfFirst.direction, 0, second.direction, 0);
    const Row a = row(lastOfFirst.coefficient, 0) * coupling;
    const Row b = row(second.coefficient, 0) * coupling;
    const Row dlBefore = (row(lastOfFirst.rhs, 0) - a * row(second.rhs, 0)) / (one - a * b);
    row(before, 0) = dlBefore;
    row(after, 0) = row(second.rhs, 0) - b * dlBefore;
}

void ChainSolver::substituteFirst(const Reduction& first, const Reduction& second, Real* lambda) {
    const std::size_t m = length_;
    Real* dl = spring_[6].data();
    const Reduction lastOfFirst{{first.direction[0] + (m - 1) * L, first.direction[1] + (m - 1) * L,
                                 first.direction[2] + (m - 1) * L},
                                first.coefficient + (m - 1) * L,
                                first.rhs + (m - 1) * L};
    Row after;
    meet(lastOfFirst, second, dl + (m - 1) * L, reinterpret_cast<Real*>(&after));
    for (std::size_t k = m - 1; k-- > 0;)
        row(dl, k) = row(first.rhs, k) - row(first.coefficient, k) * row(dl, k + 1);
    for (std::size_t e = 0; e < m * L; ++e) lambda[e] += dl[e];
    const Real* w = particle_[6].data();
    for (int a = 0; a < 3; ++a) {
        const Real* n = first.direction[a];
        Real* out = particle_[3 + a].data();
        for (std::size_t e = 0; e < L; ++e) out[e] = -w[e] * (dl[e] * n[e]);
        for (std::size_t e = L; e < m * L; ++e)
            out[e] = w[e] * (dl[e - L] * n[e - L] - dl[e] * n[e]);
        // The meeting particle, between the halves.
        const Row across = row(second.direction[a], 0) * after;
        for (std::size_t l = 0; l < L; ++l) {
            const std::size_t e = m * L + l;
            out[e] = w[e] * (dl[e - L] * n[e - L] - across[l]);
        }
    }
}

void ChainSolver::substituteSecond(const Reduction& lastOfFirst, const Reduction& second,
                                   Real* lambda) {
    const std::size_t m = length_;
    Real* dl = spring_[6].data();
    Row before;
    meet(lastOfFirst, second, reinterpret_cast<Real*>(&before), dl);
    for (std::size_t k = 1; k < m; ++k)
        row(dl, k) = row(second.rhs, k) - row(second.coefficient, k) * row(dl, k - 1);
    for (std::size_t e = 0; e < m * L; ++e) lambda[e] += dl[e];
    const Real* w = particle_[6].data();
    for (int a = 0; a < 3; ++a) {
        const Real* n = second.direction[a];
        Real* out = particle_[3 + a].data();
        for (std::size_t e = L; e < m * L; ++e)
            out[e] = w[e] * (dl[e - L] * n[e - L] - dl[e] * n[e]);
        for (std::size_t e = m * L; e < (m + 1) * L; ++e) out[e] = w[e] * (dl[e - L] * n[e - L]);
    }
}

}  // namespace weft::xpbd
