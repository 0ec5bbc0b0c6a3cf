#include "BlockSystem.h"

#include <weft/Parallel.h>

#include <algorithm>
#include <cmath>

namespace weft::implicit_euler {

namespace {

// Dot products are summed per chunk of this many particles, then chunk by chunk: the same
// additions in the same order whatever the number of threads.
constexpr std::size_t kChunk = 2048;
// Parts no smaller than this many particles: waking a thread costs about as much as a few
// thousand cheap particle updates, and an iteration has half a dozen loops.
constexpr std::size_t kGrain = 2048;

BlockSystem::Mat3d toDouble(const Mat3& m) { return m.cast<double>(); }

}  // namespace

void BlockSystem::assemble(const ForceJacobian& jacobian, const std::vector<Real>& mass,
                           const std::vector<Real>& invMass, double h, int threads) {
    jacobian_ = &jacobian;
    const std::size_t n = mass.size();
    const std::size_t pairs = jacobian.pairs.size();
    const double h2 = h * h;

    // Pairs per particle by a counting sort over their ends, in increasing pair order.
    offsets_.assign(n + 1, 0);
    for (const ForceJacobian::Pair& pair : jacobian.pairs) {
        ++offsets_[std::size_t(pair.i) + 1];
        ++offsets_[std::size_t(pair.j) + 1];
    }
    for (std::size_t p = 0; p < n; ++p) offsets_[p + 1] += offsets_[p];
    pairOf_.resize(offsets_[n]);
    other_.resize(offsets_[n]);
    {
        std::vector<std::uint32_t> next(offsets_.begin(), offsets_.end() - 1);
        for (std::size_t e = 0; e < pairs; ++e) {
            const ForceJacobian::Pair& pair = jacobian.pairs[e];
            const std::uint32_t atI = next[std::size_t(pair.i)]++,
                                atJ = next[std::size_t(pair.j)]++;
            pairOf_[atI] = pairOf_[atJ] = std::uint32_t(e);
            other_[atI] = std::uint32_t(pair.j);
            other_[atJ] = std::uint32_t(pair.i);
        }
    }

    // Single precision, like the derivatives they come from: the products with them are
    // summed in double, and the matrix is read once per iteration, so its size is the cost.
    coupling_.resize(pairs);
    parallelFor(
        threads, pairs,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t e = begin; e < end; ++e)
                coupling_[e] =
                    (h * toDouble(jacobian.pairs[e].dfdv) + h2 * toDouble(jacobian.pairs[e].dfdx))
                        .cast<Real>();
        },
        kGrain);

    fixed_.resize(n);
    diagonal_.resize(n);
    inverse_.resize(n);
    parallelFor(
        threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                fixed_[p] = invMass[p] == Real(0);
                Mat3d a = double(mass[p]) * Mat3d::Identity();
                for (std::uint32_t k = offsets_[p]; k < offsets_[p + 1]; ++k)
                    a += coupling_[pairOf_[k]].cast<double>();
                diagonal_[p] = a;
            }
        },
        kGrain);
    // Blocks of forces on single particles, in list order (a particle may have several).
    for (const ForceJacobian::Block& block : jacobian.blocks)
        diagonal_[std::size_t(block.p)] -= h * toDouble(block.dfdv) + h2 * toDouble(block.dfdx);
    parallelFor(
        threads, n,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p)
                inverse_[p] = fixed_[p] ? Mat3d(Mat3d::Zero()) : Mat3d(diagonal_[p].inverse());
        },
        kGrain);
}

void BlockSystem::multiply(const std::vector<Vec3d>& x, std::vector<Vec3d>& y, int threads) const {
    y.resize(x.size());
    parallelFor(
        threads, x.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                if (fixed_[p]) {
                    y[p].setZero();
                    continue;
                }
                Vec3d sum = diagonal_[p] * x[p];
                for (std::uint32_t k = offsets_[p]; k < offsets_[p + 1]; ++k)
                    sum -= coupling_[pairOf_[k]].cast<double>() * x[other_[k]];
                y[p] = sum;
            }
        },
        kGrain);
}

template <class Vector>
void BlockSystem::addStiffnessTimesOf(const std::vector<Vector>& v, std::vector<Vec3d>& y,
                                      double h2, int threads) const {
    const std::vector<ForceJacobian::Pair>& pairs = jacobian_->pairs;
    parallelFor(
        threads, v.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                Vec3d sum = Vec3d::Zero();
                const Vec3d vp = v[p].template cast<double>();
                for (std::uint32_t k = offsets_[p]; k < offsets_[p + 1]; ++k)
                    sum += toDouble(pairs[pairOf_[k]].dfdx) *
                           (v[other_[k]].template cast<double>() - vp);
                y[p] += h2 * sum;
            }
        },
        kGrain);
    for (const ForceJacobian::Block& block : jacobian_->blocks)
        y[std::size_t(block.p)] +=
            h2 * (toDouble(block.dfdx) * v[std::size_t(block.p)].template cast<double>());
}

void BlockSystem::addStiffnessTimes(const std::vector<Vec3>& v, std::vector<Vec3d>& y, double h2,
                                    int threads) const {
    addStiffnessTimesOf(v, y, h2, threads);
}

void BlockSystem::addStiffnessTimes(const std::vector<Vec3d>& v, std::vector<Vec3d>& y, double h2,
                                    int threads) const {
    addStiffnessTimesOf(v, y, h2, threads);
}

double BlockSystem::dot(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b,
                        int threads) const {
    const std::size_t n = a.size();
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    partial_.assign(chunks, 0.0);
    parallelFor(threads, chunks, [&](std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c) {
            double sum = 0;
            const std::size_t last = std::min(n, (c + 1) * kChunk);
            for (std::size_t p = c * kChunk; p < last; ++p) sum += a[p].dot(b[p]);
            partial_[c] = sum;
        }
    });
    double total = 0;
    for (double s : partial_) total += s;
    return total;
}

bool BlockSystem::updateGraph(SpringGraphPreconditioner& graph, const std::vector<Real>& mass,
                              int threads) {
    const std::vector<ForceJacobian::Pair>& pairs = jacobian_->pairs;
    graphI_.resize(pairs.size());
    graphJ_.resize(pairs.size());
    graphWeight_.resize(pairs.size());
    parallelFor(
        threads, pairs.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t e = begin; e < end; ++e) {
                graphI_[e] = std::uint32_t(pairs[e].i);
                graphJ_[e] = std::uint32_t(pairs[e].j);
                graphWeight_[e] = double(coupling_[e].trace());
            }
        },
        kGrain);
    graphMass_.assign(mass.begin(), mass.end());
    return graph.update(graphI_, graphJ_, graphWeight_, graphMass_, fixed_);
}

BlockSystem::Result BlockSystem::solve(const std::vector<Vec3d>& b, std::vector<Vec3d>& x,
                                       double tolerance, int maxIterations, int threads,
                                       const SpringGraphPreconditioner* graph) {
    const std::size_t n = b.size();
    x.assign(n, Vec3d::Zero());
    r_.resize(n);
    z_.resize(n);
    d_.resize(n);
    q_.resize(n);
    const auto forEach = [&](auto&& body) {
        parallelFor(
            threads, n,
            [&](std::size_t begin, std::size_t end) {
                for (std::size_t p = begin; p < end; ++p) body(p);
            },
            kGrain);
    };
    // r = S b, z = P r, d = z: the filter leaves the pins' components at zero throughout.
    forEach([&](std::size_t p) {
        r_[p] = fixed_[p] ? Vec3d(Vec3d::Zero()) : b[p];
        if (!graph) z_[p] = inverse_[p] * r_[p];
    });
    if (graph) graph->apply(r_, z_);
    forEach([&](std::size_t p) { d_[p] = z_[p]; });
    Result result;
    const double bb = dot(r_, r_, threads);
    const double target = tolerance * tolerance * bb;
    if (!(bb > 0)) {
        result.converged = true;
        return result;
    }
    double rz = dot(r_, z_, threads);
    double rr = bb;
    for (int it = 0; it < maxIterations; ++it) {
        multiply(d_, q_, threads);
        const double dq = dot(d_, q_, threads);
        // A positive definite matrix gives d . A d > 0; anything else (a force whose
        // derivatives are not definite) stops the iteration where it is.
        if (!(dq > 0)) break;
        const double alpha = rz / dq;
        forEach([&](std::size_t p) {
            x[p] += alpha * d_[p];
            r_[p] -= alpha * q_[p];
            if (!graph) z_[p] = inverse_[p] * r_[p];
        });
        result.iterations = it + 1;
        rr = dot(r_, r_, threads);
        if (rr <= target) break;
        if (graph) graph->apply(r_, z_);
        const double rzNext = dot(r_, z_, threads);
        const double beta = rzNext / rz;
        rz = rzNext;
        forEach([&](std::size_t p) { d_[p] = z_[p] + beta * d_[p]; });
    }
    result.residual = std::sqrt(rr / bb);
    result.converged = rr <= target;
    return result;
}

}  // namespace weft::implicit_euler
