#include "Tethers.h"

#include "LensBlock.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

namespace weft::xpbd {

namespace {

// 1 / cos(22.5 deg): the most a path along a grid's springs (rows, columns, diagonals) is
// longer than the straight line between its ends.
constexpr double kGridDetour = 1.0823922002923940;

// The nearest point to p within |x - a| <= r, given d2 = |p - a|^2 > r^2.
Vec3 ontoSphere(const Vec3& p, const Vec3& a, Real r, Real d2) {
    return a + (p - a) * (r / std::sqrt(d2));
}

using Axis = Tethers::Axis;

// The nearest point to p of the circle where two spheres meet: centre a + t u in the plane
// normal to u, radius sqrt(rho2). On the axis every point of the circle is as near; spheres
// that only touch (a taut edge between two pins) have the circle's centre as their only point.
Vec3 ontoCircle(const Vec3& p, const Vec3& a, Real t, Real rho2, const Axis& axis) {
    const Vec3 centre = a + t * axis.u;
    Vec3 radial = p - centre;
    radial -= radial.dot(axis.u) * axis.u;
    const Real l2 = radial.squaredNorm();
    if (!(l2 > Real(0)) || !(rho2 > Real(0))) return centre;
    return centre + radial * std::sqrt(rho2 / l2);
}

}  // namespace

// Where the spheres meet in a circle (the usual lens), which part of the lens' surface is
// nearest to p follows from p's coordinate tp along the axis: sphere A's points inside ball B
// are those at axial coordinate t (the circle's) or more, sphere B's inside ball A those at t
// or less, and p's projections onto the spheres lie at ra tp / |p - a| and at
// span + rb (tp - span) / |p - b| along the axis. Comparing those with t takes no square root
// (signs and squares), where projecting onto both spheres and testing the points took two
// square roots and two divisions before reaching the circle, the answer for most tethered
// particles of a hanging cloth. Spheres that do not meet in a circle (one ball inside the
// other, or touching) take the projections and their tests.
Vec3 Tethers::nearestInLens(const Vec3& p, const Vec3& a, Real ra, Real da2, const Vec3& b, Real rb,
                            Real db2, const Axis& axis) {
    const bool outsideA = da2 > ra * ra, outsideB = db2 > rb * rb;
    if (!outsideA && !outsideB) return p;
    const bool hasAxis = axis.span > Real(0);
    const Real t = hasAxis ? (axis.span2 + ra * ra - rb * rb) * axis.halfInverse : Real(0);
    const Real rho2 = ra * ra - t * t;
    if (hasAxis && rho2 > Real(0)) {
        const Real tp = (p - a).dot(axis.u);
        if (outsideA && timesRootAtMost(t, da2, ra * tp)) return ontoSphere(p, a, ra, da2);
        if (outsideB && timesRootAtMost(axis.span - t, db2, rb * (axis.span - tp)))
            return ontoSphere(p, b, rb, db2);
        return ontoCircle(p, a, t, rho2, axis);
    }
    if (outsideA) {
        const Vec3 q = ontoSphere(p, a, ra, da2);
        if ((q - b).squaredNorm() <= rb * rb) return q;
    }
    if (outsideB) {
        const Vec3 q = ontoSphere(p, b, rb, db2);
        if ((q - a).squaredNorm() <= ra * ra) return q;
    }
    if (!hasAxis) return ontoSphere(p, a, ra, da2);
    return ontoCircle(p, a, t, rho2, axis);
}

std::size_t Tethers::count() const {
    return static_cast<std::size_t>(std::count_if(anchor_.begin(), anchor_.end(),
                                                  [](Index a) { return a >= 0; }));
}

std::size_t Tethers::blocksSharingAnchors() const {
    return static_cast<std::size_t>(std::count_if(blockPair_.begin(), blockPair_.end(),
                                                  [](Index pair) { return pair >= 0; }));
}

void Tethers::update(const Cloth& cloth) {
    const std::size_t n = cloth.particleCount();
    if (!built_ || particles_ != n || springs_ != cloth.springs.size() ||
        topology_ != cloth.springs.topologyRevision())
        return build(cloth);
    // Every substep, on the calling thread while the others wait: blocks without a pinned
    // particle, nearly all of them, are passed over by a count that compiles to a few vector
    // compares; only a block with one is compared particle by particle with the pins.
    constexpr std::size_t kBlock = 64;
    const Real* invMass = cloth.invMass.data();
    std::size_t k = 0;
    for (std::size_t first = 0; first < n; first += kBlock) {
        const std::size_t last = std::min(n, first + kBlock);
        unsigned zeros = 0;
        for (std::size_t p = first; p < last; ++p) zeros += invMass[p] == Real(0) ? 1u : 0u;
        if (zeros == 0) continue;
        for (std::size_t p = first; p < last; ++p) {
            if (invMass[p] != Real(0)) continue;
            if (k == pinned_.size() || pinned_[k] != Index(p)) return build(cloth);
            ++k;
        }
    }
    if (k != pinned_.size()) build(cloth);
}

void Tethers::build(const Cloth& cloth) {
    const std::size_t n = cloth.particleCount();
    const SpringArrays& springs = cloth.springs;
    built_ = true;
    particles_ = n;
    springs_ = springs.size();
    topology_ = springs.topologyRevision();
    pinned_.clear();
    for (std::size_t p = 0; p < n; ++p)
        if (cloth.invMass[p] == Real(0)) pinned_.push_back(Index(p));
    anchor_.assign(2 * n, -1);
    length_.assign(2 * n, 0);
    blockPair_.clear();
    if (pinned_.empty()) return;

    // Springs per particle (any kind of positive stiffness), for the paths.
    std::vector<std::size_t> offsets(n + 1, 0);
    for (std::size_t s = 0; s < springs.size(); ++s) {
        if (!(springs.stiffness[s] > 0)) continue;
        ++offsets[std::size_t(springs.i[s]) + 1];
        ++offsets[std::size_t(springs.j[s]) + 1];
    }
    for (std::size_t p = 0; p < n; ++p) offsets[p + 1] += offsets[p];
    std::vector<std::pair<Index, double>> neighbours(offsets[n]);
    {
        std::vector<std::size_t> next(offsets.begin(), offsets.end() - 1);
        for (std::size_t s = 0; s < springs.size(); ++s) {
            if (!(springs.stiffness[s] > 0)) continue;
            const Index a = springs.i[s], b = springs.j[s];
            neighbours[next[std::size_t(a)]++] = {b, double(springs.restLength[s])};
            neighbours[next[std::size_t(b)]++] = {a, double(springs.restLength[s])};
        }
    }

    // Dijkstra from all pins at once, where each particle is settled by at most two
    // different pins: the two nearest along the springs, with their path lengths.
    using Entry = std::tuple<double, Index, Index>;  // path length, particle, pin
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    std::vector<double> path(2 * n, std::numeric_limits<double>::infinity());
    std::vector<Index> source(2 * n, -1);
    std::vector<unsigned char> settled(n, 0);
    for (Index pin : pinned_) queue.emplace(0.0, pin, pin);
    while (!queue.empty()) {
        const auto [d, p, pin] = queue.top();
        queue.pop();
        const std::size_t q = std::size_t(p);
        if (settled[q] == 2 || (settled[q] == 1 && source[2 * q] == pin)) continue;
        path[2 * q + settled[q]] = d;
        source[2 * q + settled[q]] = pin;
        ++settled[q];
        for (std::size_t e = offsets[q]; e < offsets[q + 1]; ++e) {
            const auto [next, length] = neighbours[e];
            const std::size_t r = std::size_t(next);
            if (settled[r] == 2 || (settled[r] == 1 && source[2 * r] == pin)) continue;
            queue.emplace(d + length, next, pin);
        }
    }

    pairs_.clear();
    pair_.assign(n, -1);
    std::map<std::pair<Index, Index>, Index> pairIndex;
    for (std::size_t p = 0; p < n; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        if (settled[p] > 0) {
            const std::pair<Index, Index> key(source[2 * p],
                                              settled[p] == 2 ? source[2 * p + 1] : -1);
            const auto [at, added] = pairIndex.emplace(key, Index(pairs_.size()));
            if (added) pairs_.push_back(key);
            pair_[p] = at->second;
        }
        for (int k = 0; k < settled[p]; ++k) {
            const Index pin = source[2 * p + k];
            const double straight = double((cloth.restX[p] - cloth.restX[pin]).norm());
            anchor_[2 * p + k] = pin;
            length_[2 * p + k] =
                static_cast<Real>(std::max(straight, path[2 * p + k] / kGridDetour));
        }
    }

    constexpr std::size_t kBlock = LensBlock::kSize;
    blockPair_.assign(n / kBlock, -1);
    for (std::size_t block = 0; block < blockPair_.size(); ++block) {
        const std::size_t first = block * kBlock;
        const Index pair = pair_[first];
        if (pair < 0 || pairs_[std::size_t(pair)].second < 0) continue;
        const auto [a, b] = pairs_[std::size_t(pair)];
        bool shared = true;
        for (std::size_t p = first; shared && p < first + kBlock; ++p) {
            const Index q = pair_[p];
            shared = q == pair || (q >= 0 && pairs_[std::size_t(q)] == std::make_pair(b, a));
        }
        if (shared) blockPair_[block] = pair;
    }
}

void Tethers::measureAxes(const Cloth& cloth) {
    const std::vector<Vec3>& x = cloth.x;
    // Once per pair of anchors (particles share a few pairs).
    axes_.resize(pairs_.size());
    anchorsAt_.resize(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const auto [first, second] = pairs_[k];
        const Vec3 a = x[std::size_t(first)];
        const Vec3 b = second >= 0 ? x[std::size_t(second)] : a;
        anchorsAt_[k] = {a, b};
        const Vec3 ab = b - a;
        Axis& axis = axes_[k];
        axis.span2 = ab.squaredNorm();
        axis.span = std::sqrt(axis.span2);
        axis.u = axis.span > Real(0) ? Vec3(ab / axis.span) : Vec3(Vec3::Zero());
        axis.halfInverse = axis.span > Real(0) ? Real(0.5) / axis.span : Real(0);
    }
}

void Tethers::projectRange(Cloth& cloth, std::size_t begin, std::size_t end) const {
    if (pinned_.empty()) return;
    constexpr std::size_t kBlock = LensBlock::kSize;
    for (std::size_t p = begin; p < end;) {
        const std::size_t block = p / kBlock, last = std::min(end, (block + 1) * kBlock);
        if (p == block * kBlock && last - p == kBlock && blockPair_[block] >= 0) {
            projectBlock(cloth.x, block);
            p = last;
            continue;
        }
        for (; p < last; ++p) projectParticle(cloth.x, p);
    }
}

void Tethers::projectParticle(std::vector<Vec3>& x, std::size_t p) const {
    if (pair_[p] < 0) return;
    const std::size_t pair = std::size_t(pair_[p]);
    const auto& [a, b] = anchorsAt_[pair];
    const Real ra = length_[2 * p];
    const Real da2 = (x[p] - a).squaredNorm();
    if (pairs_[pair].second < 0) {
        if (da2 > ra * ra) x[p] = ontoSphere(x[p], a, ra, da2);
        return;
    }
    const Real rb = length_[2 * p + 1];
    const Real db2 = (x[p] - b).squaredNorm();
    // Most particles are within their tethers.
    if (da2 <= ra * ra && db2 <= rb * rb) return;
    const Axis& axis = axes_[pair];
    // Pins moved further apart than the cloth between them reaches: both tethers cannot
    // hold, and the nearer one does.
    if (axis.span > ra + rb) {
        if (da2 > ra * ra) x[p] = ontoSphere(x[p], a, ra, da2);
        return;
    }
    x[p] = nearestInLens(x[p], a, ra, da2, b, rb, db2, axis);
}

void Tethers::projectBlock(std::vector<Vec3>& x, std::size_t block) const {
    // Below this many particles beyond their tethers, the block's few go one at a time.
    constexpr std::size_t kSideBySideFrom = 12;
    constexpr std::size_t kBlock = LensBlock::kSize;
    const std::size_t first = block * kBlock;
    const std::size_t pair = std::size_t(blockPair_[block]);
    const auto& [a, b] = anchorsAt_[pair];
    const Axis& axis = axes_[pair];
    LensBlock lens;
    for (std::size_t i = 0; i < kBlock; ++i) {
        const std::size_t p = first + i;
        lens.x[i] = x[p].x();
        lens.y[i] = x[p].y();
        lens.z[i] = x[p].z();
        lens.ra[i] = length_[2 * p];
        lens.rb[i] = length_[2 * p + 1];
        lens.swapped[i] = pair_[p] != blockPair_[block];  // the block's anchors, b first
    }
    const std::size_t outside = lens.findOutside(a, b);
    if (outside == 0) return;
    if (outside < kSideBySideFrom || !(axis.span > Real(0))) {
        for (std::size_t i = 0; i < kBlock; ++i)
            if (lens.outside[i]) projectParticle(x, first + i);
        return;
    }
    lens.project(a, b, axis);
    for (std::size_t i = 0; i < kBlock; ++i) {
        if (!lens.outside[i]) continue;
        if (lens.needsScalar[i])
            projectParticle(x, first + i);
        else
            x[first + i] = Vec3(lens.x[i], lens.y[i], lens.z[i]);
    }
}

}  // namespace weft::xpbd
