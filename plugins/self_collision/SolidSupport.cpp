#include "SolidSupport.h"

namespace weft::self_collision {

void SolidSupport::begin(std::span<Collider* const> colliders, const std::vector<Real>& invMass,
                         double selfThickness) {
    solids_.clear();
    for (const Collider* c : colliders) {
        const auto* solid = dynamic_cast<const SurfaceCollider*>(c);
        if (solid && solid->response().kind == ContactResponse::Kind::Contact)
            solids_.push_back(solid);
    }
    margin_ = restingMargin(selfThickness);
    invMass_ = &invMass;
    held_.assign(invMass.size(), 0);
    rests_.assign(solids_.empty() ? 0 : invMass.size(), -1);
}

bool SolidSupport::restsOnSolid(Index p, std::span<const Vec3> x) {
    if (solids_.empty()) return false;
    signed char& judged = rests_[p];
    if (judged < 0) {
        judged = 0;
        for (const SurfaceCollider* solid : solids_)
            if (solid->signedDistance(x[p]) < Real(solid->response().thickness + margin_)) {
                judged = 1;
                break;
            }
    }
    return judged == 1;
}

bool SolidSupport::primitiveHeld(const PairContact& contact, int first, int last,
                                 std::span<const Vec3> x) {
    for (int k = first; k < last; ++k) {
        const Index p = contact.particle[k];
        if ((*invMass_)[p] == Real(0)) continue;  // pinned: no more held than it was
        if (held_[p] || restsOnSolid(p, x)) return true;
    }
    return false;
}

void SolidSupport::weigh(PairContact& contact, bool edges, std::span<const Vec3> x) {
    const int split = edges ? 2 : 1;
    const bool firstHeld = primitiveHeld(contact, 0, split, x);
    const bool secondHeld = primitiveHeld(contact, split, 4, x);
    for (int k = 0; k < 4; ++k) {
        const Index p = contact.particle[k];
        const bool side = k < split ? firstHeld : secondHeld;
        const bool heavy = firstHeld != secondHeld && side;
        contact.inverseMass[k] = heavy || held_[p] ? 0.0 : double((*invMass_)[p]);
    }
}

void SolidSupport::hold(Index p) { held_[p] = 1; }

bool SolidSupport::tooDeep(const Vec3& p) const {
    for (const SurfaceCollider* solid : solids_)
        if (solid->signedDistance(p) < Real(solid->response().thickness) - kDepthTolerance)
            return true;
    return false;
}

}  // namespace weft::self_collision
