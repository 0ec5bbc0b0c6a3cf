#pragma once
// Long-range attachments (Kim, Chentanez, Müller 2012, "Long range attachments: a method to
// simulate inextensible clothing in computer games"): every free particle is kept within
// its rest distance of the two pinned particles nearest to it along the cloth.
//
// A cloth hanging from pins carries its whole weight through the few springs around each
// pin. Spring projections move that load one spring, or one chain, per iteration, so the
// springs at the pins stretch until enough iterations have passed; a tether from each
// particle straight to the pin holds it at once. Tethers are unilateral (|x - anchor| <= d):
// they never pull a particle that is closer than its rest distance, so folds, swinging and
// compression are left to the springs.
//
// The rest distance d to an anchor is the straight distance in the rest shape, exact for
// cloth that is flat where it lies between the two, and never less than the shortest path
// along the springs divided by 1/cos(22.5 deg) = 1.0824: paths along a grid's springs are
// at most that much longer than the straight line, so on a grid d is the straight distance,
// while around a slit or over a curved rest shape the path's length takes over. A particle
// that no spring path joins to any pin (a piece torn off) has no tether.

#include <weft/Cloth.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace weft::xpbd {

class Tethers {
public:
    // The line through two anchors: its direction and length, for the circles where the
    // spheres around them meet.
    struct Axis {
        Vec3 u;
        Real span, span2, halfInverse;  // |b - a|, its square, 1 / (2 |b - a|)
    };

    // Rebuilds the tethers when the pinned particles or the spring topology changed since
    // the last build; cheap otherwise (one pass over the inverse masses).
    void update(const Cloth& cloth);
    // Measures where the anchors are and the lines between them; then projectRange() puts
    // the particles of [begin, end) back within their tethers, each particle independently and
    // reading no other particle (the anchors' positions are those measured), so that ranges
    // may run on any threads while others write the rest of the cloth.
    void measureAxes(const Cloth& cloth);
    void projectRange(Cloth& cloth, std::size_t begin, std::size_t end) const;
    // The nearest point to p within both balls |x - a| <= ra and |x - b| <= rb, which meet
    // (|a - b| <= ra + rb); da2 and db2 are p's squared distances to a and b, and the axis is
    // the line from a to b.
    static Vec3 nearestInLens(const Vec3& p, const Vec3& a, Real ra, Real da2, const Vec3& b,
                              Real rb, Real db2, const Axis& axis);
    bool active() const { return !pinned_.empty(); }

    std::size_t count() const;
    // Blocks of particles that projectRange projects side by side (LensBlock), their
    // particles sharing both anchors.
    std::size_t blocksSharingAnchors() const;
    // Anchor and rest distance of particle p's first (nearest) and second tether; anchor -1
    // where it has none.
    Index anchor(std::size_t p, int which) const { return anchor_[2 * p + which]; }
    Real length(std::size_t p, int which) const { return length_[2 * p + which]; }

private:
    void build(const Cloth& cloth);
    // Block b of LensBlock::kSize particles at once, when blockPair_[b] names its anchors.
    void projectBlock(std::vector<Vec3>& x, std::size_t block) const;
    void projectParticle(std::vector<Vec3>& x, std::size_t p) const;

    std::vector<Index> pinned_;  // the anchors of the last build, increasing
    std::uint64_t topology_ = 0;
    std::size_t particles_ = 0, springs_ = 0;
    bool built_ = false;
    std::vector<Index> anchor_;  // two per particle
    std::vector<Real> length_;
    // The distinct pairs of anchors (second -1 for a particle with one tether), and each
    // particle's pair (-1: no tether).
    std::vector<std::pair<Index, Index>> pairs_;
    std::vector<Index> pair_;
    // Per pair, as measureAxes found them: the line between its anchors, and where they are.
    std::vector<Axis> axes_;
    std::vector<std::pair<Vec3, Vec3>> anchorsAt_;
    // Per block of LensBlock::kSize particles: the pair of anchors every particle of it has
    // two tethers to (its first particle's, nearest first; the others' in either order), or
    // -1 (a pin in the block, a particle with fewer tethers, another pair of anchors).
    std::vector<Index> blockPair_;
};

}  // namespace weft::xpbd
