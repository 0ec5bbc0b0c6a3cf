#pragma once
// The inverse masses of the self-collision's pair responses, and its place beside the solids
// (plane, sphere, mesh): what the self-collision does must not undo what the solid colliders,
// which ran before it in the substep, did.
//
// - A primitive (the vertex, the face or an edge of a pair) that rests on a solid, one of its
//   particles within the solid's thickness and a margin, does not move in the pair's
//   response when the other primitive is free: a layer of cloth falling onto one lying on the
//   ground pushes itself up, not the lower layer into the ground. This is the mass scaling
//   that position based solvers use for stacks (Macklin, Müller, Chentanez, Kim, "Unified
//   particle physics for real-time applications", SIGGRAPH 2014), taken to its limit for
//   what a solid holds. The whole primitive is held, not only its resting particles: moving
//   only the free end of an edge whose other end rests would take a correction divided by
//   that end's weight, however small. A pair both of whose primitives rest keeps its masses.
// - A particle that the fail-safe put back to its start is held there for the rest of the
//   call (hold()), its primitives with it, by the same rule.
// - A particle that the responses still carried deeper into a solid than the solid's
//   thickness less a tolerance is reported (tooDeep()), and the self-collision puts it back
//   where the substep started it, which satisfied both (see SelfCollider.h).
//
// Only solids with the contact response count: the report's rule (`stop`) promises no
// distance.

#include "PairResponse.h"

#include <weft/Collider.h>
#include <weft/SurfaceCollider.h>

#include <span>
#include <vector>

namespace weft::self_collision {

class SolidSupport {
public:
    // How much farther from a solid than its thickness a particle still rests on it: half
    // the self-collision's thickness, so that a second layer lying on the first does not.
    static double restingMargin(double selfThickness) { return 0.5 * selfThickness; }
    // How much closer than its thickness a particle may come to a solid before it is put
    // back: half the millimetre that the scenes' tests allow.
    static constexpr Real kDepthTolerance = Real(5e-4);

    // For one call of the self-collision: the contact solids among `colliders`, and the
    // cloth's inverse masses to start from.
    void begin(std::span<Collider* const> colliders, const std::vector<Real>& invMass,
               double selfThickness);
    // Sets contact.inverseMass for the pair's response: the particles' inverse masses, with
    // 0 for the whole of a primitive that rests on a solid at x or holds a held particle,
    // when the other primitive does neither. `edges` tells an edge-edge pair (two particles
    // a side) from a vertex-face one (one, then three). A particle is judged once per call,
    // where it first comes up.
    void weigh(PairContact& contact, bool edges, std::span<const Vec3> x);
    // Keeps particle p where it is for the rest of the call.
    void hold(Index p);
    // Whether a particle at p is deeper in a solid than the solid's thickness allows.
    bool tooDeep(const Vec3& p) const;
    bool anySolid() const { return !solids_.empty(); }

private:
    bool restsOnSolid(Index p, std::span<const Vec3> x);
    // Whether particles [first, last) of the pair are held or rest on a solid.
    bool primitiveHeld(const PairContact& contact, int first, int last, std::span<const Vec3> x);

    std::vector<const SurfaceCollider*> solids_;
    double margin_ = 0;
    const std::vector<Real>* invMass_ = nullptr;  // the cloth's
    std::vector<char> held_;
    std::vector<signed char> rests_;  // -1 not judged yet, 0 no, 1 resting
};

}  // namespace weft::self_collision
