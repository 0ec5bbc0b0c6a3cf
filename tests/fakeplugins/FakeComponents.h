#pragma once
// Minimal components for the registry tests.
#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Force.h>

namespace fake {

// Adds `force` to every particle.
class ConstantForce : public weft::Force {
public:
    ConstantForce() { params().vec3("force", force_, weft::Vec3d(0, 0, 1)).unit("N"); }
    void addForces(const weft::StepContext&, weft::Cloth& cloth) override {
        for (auto& f : cloth.force) f += force_.cast<weft::Real>();
    }

private:
    weft::Vec3d force_;
};

// The half-space y < height.
class Floor : public weft::Collider {
public:
    Floor() { params().real("height", height_, 0.0).unit("m"); }
    void resolve(const weft::StepContext&, weft::Cloth& cloth) override {
        for (auto& p : cloth.x) p.y() = std::max(p.y(), weft::Real(height_));
    }
    weft::Real signedDistance(const weft::Vec3& p) const override {
        return p.y() - weft::Real(height_);
    }

private:
    double height_;
};

}  // namespace fake
