#include "SpringGraphPreconditioner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace weft::implicit_euler {

bool SpringGraphPreconditioner::samePattern(const std::vector<std::uint32_t>& pairI,
                                            const std::vector<std::uint32_t>& pairJ,
                                            const std::vector<unsigned char>& fixed) const {
    return analysed_ && pairI == pairI_ && pairJ == pairJ_ && fixed == fixed_;
}

bool SpringGraphPreconditioner::drifted(const std::vector<double>& weight,
                                        const std::vector<double>& diagonal) const {
    const auto far = [](double now, double then) {
        return std::abs(now - then) > kRefactorDrift * std::max(std::abs(then), 1e-300);
    };
    // Pairs left out of P on both sides of the comparison cannot have changed it.
    const double light = kStiffFraction * heaviest_;
    for (std::size_t e = 0; e < weight.size(); ++e)
        if ((weight[e] >= light || weight_[e] >= light) && far(weight[e], weight_[e])) return true;
    for (std::size_t p = 0; p < diagonal.size(); ++p)
        if (far(diagonal[p], diagonal_[p])) return true;
    return false;
}

bool SpringGraphPreconditioner::update(const std::vector<std::uint32_t>& pairI,
                                       const std::vector<std::uint32_t>& pairJ,
                                       const std::vector<double>& weight,
                                       const std::vector<double>& diagonal,
                                       const std::vector<unsigned char>& fixed) {
    const bool pattern = samePattern(pairI, pairJ, fixed);
    if (pattern && !drifted(weight, diagonal)) return false;
    pairI_ = pairI;
    pairJ_ = pairJ;
    fixed_ = fixed;
    weight_ = weight;
    diagonal_ = diagonal;
    factor(pairI, pairJ);
    return true;
}

void SpringGraphPreconditioner::factor(const std::vector<std::uint32_t>& pairI,
                                       const std::vector<std::uint32_t>& pairJ) {
    const int n = int(diagonal_.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(std::size_t(n) + 3 * pairI.size());
    std::vector<double> diagonal(diagonal_);
    for (int p = 0; p < n; ++p)
        if (fixed_[std::size_t(p)]) diagonal[std::size_t(p)] = 1;
    double heaviest = 0;
    for (double w : weight_) heaviest = std::max(heaviest, w);
    heaviest_ = heaviest;
    for (std::size_t e = 0; e < pairI.size(); ++e) {
        const std::uint32_t i = pairI[e], j = pairJ[e];
        const double w = std::max(0.0, weight_[e]);
        if (i == j || w == 0 || w < kStiffFraction * heaviest) continue;
        // A pin is a boundary: the free end keeps the edge's weight on its diagonal.
        if (!fixed_[i]) diagonal[i] += w;
        if (!fixed_[j]) diagonal[j] += w;
        if (fixed_[i] || fixed_[j]) continue;
        // The lower triangle only, which is all the factorisation reads.
        entries.emplace_back(int(std::max(i, j)), int(std::min(i, j)), -w);
    }
    for (int p = 0; p < n; ++p) entries.emplace_back(p, p, diagonal[std::size_t(p)]);
    Matrix matrix(n, n);
    matrix.setFromTriplets(entries.begin(), entries.end());
    // Analysed whenever the matrix's pattern (its compressed structure) differs from the one
    // analysed, which new pairs, pins or particles change, and so does a weight that crosses
    // the stiff fraction: Eigen's numeric factorisation on a pattern other than the one
    // analysed writes past its arrays.
    const int* outer = matrix.outerIndexPtr();
    const int* inner = matrix.innerIndexPtr();
    const int* innerEnd = inner + matrix.nonZeros();
    if (!analysed_ ||
        !std::equal(outer, outer + n + 1, analysedOuter_.begin(), analysedOuter_.end()) ||
        !std::equal(inner, innerEnd, analysedInner_.begin(), analysedInner_.end())) {
        ldlt_.analyzePattern(matrix);
        analysedOuter_.assign(outer, outer + n + 1);
        analysedInner_.assign(inner, innerEnd);
        analysed_ = true;
    }
    ldlt_.factorize(matrix);
    if (ldlt_.info() != Eigen::Success)
        throw std::runtime_error("implicit_euler: the spring graph preconditioner's "
                                 "factorisation failed (a particle without mass?)");
    ++factorisations_;

    // Copied into flat arrays: the solve runs every iteration, three right-hand sides at once.
    // Eigen solves with P A P^T: particle p sits at position indices[p] of the ordering.
    const auto& indices = ldlt_.permutationP().indices();
    order_.assign(std::size_t(n), 0);
    for (int p = 0; p < n; ++p) order_[std::size_t(indices.size() ? indices[p] : p)] = p;
    const Matrix& l = ldlt_.matrixL().nestedExpression();
    columnStart_.assign(std::size_t(n) + 1, 0);
    row_.clear();
    lower_.clear();
    for (int c = 0; c < n; ++c) {
        for (Matrix::InnerIterator it(l, c); it; ++it) {
            if (it.row() <= c) continue;  // the unit diagonal, when stored
            row_.push_back(int(it.row()));
            lower_.push_back(it.value());
        }
        columnStart_[std::size_t(c) + 1] = int(row_.size());
    }
    inverseD_.resize(std::size_t(n));
    for (int c = 0; c < n; ++c) inverseD_[std::size_t(c)] = 1.0 / ldlt_.vectorD()[c];
}

void SpringGraphPreconditioner::apply(const std::vector<Vec3d>& r, std::vector<Vec3d>& z) const {
    const std::size_t n = order_.size();
    work_.resize(n);
    z.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t p = std::size_t(order_[k]);
        work_[k] = fixed_[p] ? Vec3d(Vec3d::Zero()) : r[p];
    }
    // L y = P r, column by column.
    for (std::size_t c = 0; c < n; ++c) {
        const Vec3d y = work_[c];
        for (int e = columnStart_[c]; e < columnStart_[c + 1]; ++e)
            work_[std::size_t(row_[std::size_t(e)])] -= lower_[std::size_t(e)] * y;
    }
    for (std::size_t c = 0; c < n; ++c) work_[c] *= inverseD_[c];
    // L^T x = D^-1 y, from the last column back.
    for (std::size_t c = n; c-- > 0;) {
        Vec3d sum = work_[c];
        for (int e = columnStart_[c]; e < columnStart_[c + 1]; ++e)
            sum -= lower_[std::size_t(e)] * work_[std::size_t(row_[std::size_t(e)])];
        work_[c] = sum;
    }
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t p = std::size_t(order_[k]);
        z[p] = fixed_[p] ? Vec3d(Vec3d::Zero()) : work_[k];
    }
}

}  // namespace weft::implicit_euler
