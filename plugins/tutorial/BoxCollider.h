#pragma once
// The tutorial's collider (docs/writing-plugins.md): a box, solid inside, written as a
// SurfaceCollider. It only describes the box in its own frame, centred at the origin with
// `half_extents`, and where that frame is (`center`); weft::SurfaceCollider does the rest:
//
// - `contact` (the default): continuous contact. A particle whose path over a substep
//   enters the box is put back on the side it came from, however fast it moves, and one
//   closer to the surface than `thickness` (5 mm by default) is put at that distance; then
//   restitution and Coulomb friction, relative to the box's own motion.
// - `stop`, the report's rule: a particle inside is put on the nearest face and stopped.
// - `velocity`, `angular_velocity` and `pivot` move the box (RigidMotion.h); a moving box
//   pushes the particles in its way and drags the ones lying on it.
//
// Its `move` action makes the box jump by an offset: particles then inside are put out
// through the nearest face, not swept along as they are by a centre that a track animates.
//
// It is drawn from its render mesh (SurfaceCollider takes the Drawable role).
//
// Its edges and corners are sharp features: SurfaceCollider keeps the cloth's edges and
// triangles, not only its particles, `thickness` from them.

#include <weft/SurfaceCollider.h>

namespace tutorial {

class BoxCollider final : public weft::SurfaceCollider {
public:
    BoxCollider();

protected:
    // Refuses a half extent that is not positive (a ParameterError naming NAME.half_extents).
    void checkShape() const override;
    // Translates the box's frame to `center` (the `move` action changes it).
    Eigen::Isometry3d placement() const override;
    // Inside: out through the face it penetrates least (that face's normal, the distance
    // negative). Outside: from the nearest surface point, so edges and corners are round.
    std::optional<weft::SurfacePoint> nearest(const weft::Vec3& p,
                                              weft::Real within) const override;
    // Where a path that starts outside first enters the box (the slabs of the three axes),
    // with the normal of the face it enters through.
    std::optional<weft::SurfacePoint> firstCrossing(const weft::Vec3& from,
                                                    const weft::Vec3& to) const override;
    weft::RenderMesh localRenderMesh() const override;
    // Its 12 edges and 8 corners (SharpFeatures::ofBox), so that no edge of the box shows
    // through a cloth triangle lying across it.
    const weft::SharpFeatures* sharpFeatures() const override;

private:
    weft::Vec3d center_;
    weft::Vec3d halfExtents_;
    // The features of the box of featuresFor_, made again when the half extents change.
    mutable weft::SharpFeatures features_;
    mutable weft::Vec3d featuresFor_ = weft::Vec3d::Zero();
};

}  // namespace tutorial
