#pragma once
// Components of a third-party plugin that take the roles of the standard ones under other
// type, parameter and action names: the tests prove that the editor, weft bench and the
// solvers find them through the roles alone (Pinning, Drawable, Overlay, SpringSource).

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Drawable.h>
#include <weft/Force.h>
#include <weft/Overlay.h>
#include <weft/Pinning.h>
#include <weft/SpringSource.h>

#include <vector>

namespace third_party {

// Clothes pegs: the vertices in `held` are fixed (inverse mass 0) and glide when moved.
class Clamps final : public weft::Constraint, public weft::Pinning {
public:
    Clamps();
    void attach(weft::Cloth& cloth) override;
    void project(const weft::StepContext& context, weft::Cloth& cloth) override;

    std::vector<weft::Index> pinnedVertices() const override { return clamped_; }
    void pin(weft::Cloth& cloth, weft::Index vertex) override;
    void unpin(weft::Cloth& cloth, weft::Index vertex) override;
    void release(weft::Cloth& cloth) override;
    void move(weft::Cloth& cloth, double time, std::optional<weft::Index> vertex,
              const weft::Vec3& offset, double duration) override;
    void pinOnly(const std::vector<weft::Index>& vertices) override;

private:
    struct Glide {
        weft::Index particle;
        weft::Vec3 from, by;
        double start, duration;
    };
    void check(const weft::Cloth& cloth, weft::Index vertex, const char* what) const;

    weft::IntList held_;
    std::vector<weft::Index> clamped_;
    std::vector<Glide> glides_;
};

// A round table top of `radius` at `centre`, facing up: an open surface. A particle that
// ends a substep just below it, within its radius, is put back on top and stops falling.
class Disc final : public weft::Collider, public weft::Drawable, public weft::Overlay {
public:
    Disc();
    void resolve(const weft::StepContext& context, weft::Cloth& cloth) override;
    // Distance to the disc (an open surface: never negative).
    weft::Real signedDistance(const weft::Vec3& p) const override;

    std::uint64_t renderRevision() const override { return params().revision(); }
    weft::RenderMesh renderMesh() const override;
    // Its normal, as an arrow a radius long from the centre.
    void addOverlay(const weft::Cloth& cloth, weft::OverlayShapes& shapes) const override;

private:
    weft::Vec3d centre_;
    double radius_ = 0.5;
};

// The report's springs under another name: Hooke plus damping along each of the cloth's
// springs, scaled by `tension` and `friction`.
class Tendons final : public weft::Force, public weft::SpringSource {
public:
    Tendons();
    void addForces(const weft::StepContext& context, weft::Cloth& cloth) override;
    double stiffnessScale() const override { return tension_; }
    double dampingScale() const override { return friction_; }

private:
    double tension_ = 1;
    double friction_ = 1;
};

}  // namespace third_party
