#pragma once
// A collider that changes nothing and keeps the positions and velocities it was given.
// Listed before the collider under test, it holds the state the integrator left, so that a
// test can compare what that collider changed.

#include <weft/Cloth.h>
#include <weft/Collider.h>

#include <vector>

namespace weft::test {

class RecordingCollider final : public Collider {
public:
    void resolve(const StepContext&, Cloth& cloth) override {
        x = cloth.x;
        v = cloth.v;
    }
    // No solid anywhere: the recorder must never look like a contact.
    Real signedDistance(const Vec3&) const override { return 1; }

    std::vector<Vec3> x, v;  // as the last resolve() saw them
};

}  // namespace weft::test
