#pragma once
// A collider whose solid is a fixed shape in its own frame, put into the world by a pose that
// may change with time: the collider's own placement (parameters such as a centre, which a
// scene track may animate) followed by its constant rigid motion (RigidMotion.h). The plane,
// the sphere and the mesh are surface colliders; each describes its shape in its own frame
// and this class does the rest:
//
// - `contact` (the default): each particle's path over the substep, from where it started
//   (StepContext::startPositions) to where the integrator put it, is looked at in the
//   solid's frame, with the pose at the start of the substep at one end and the pose at its
//   end at the other, so that neither a fast particle nor a fast solid passes through (a
//   particle that crosses the surface is put back on the side it came from). A particle
//   closer to the surface than `thickness` is put at that distance along the surface normal.
//   Restitution and Coulomb friction act on the particle's velocity relative to the surface
//   point's own velocity, so friction drags the cloth along with a moving or turning solid.
//   Then, for a solid with sharp features (sharpFeatures(), SharpFeatures.h), each edge of
//   the cloth is kept `thickness` from its sharp edges and each triangle of the cloth that far
//   from its corners, with the same response shared between the vertices (so that a table's
//   edge does not show through a cloth triangle spanning it).
// - `stop`: the report's rule of the collider (stopAt()), at the pose of the substep's end.
//
// Both run after every substep; the pose is the one at the end of that substep.

#include <weft/Collider.h>
#include <weft/ContactResponse.h>
#include <weft/Drawable.h>
#include <weft/RigidMotion.h>
#include <weft/SharpFeatures.h>
#include <weft/Stateful.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

namespace weft {

class FeatureContact;

// A point of the surface, in the solid's own frame.
struct SurfacePoint {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitY();  // unit, towards the side the query came from (outwards)
    Real distance = 0;            // of the query point from the surface, negative inside
};

class SurfaceCollider : public Collider, public Drawable, public Stateful {
public:
    // stopHelp says what the report's rule does for this solid (ContactResponse::declare).
    explicit SurfaceCollider(const std::string& stopHelp);
    ~SurfaceCollider() override;

    // Checks the thickness and the shape (checkShape()), and starts the pose over: the next
    // substep has no pose before it to move from. A front end that moves the solid between
    // steps (the editor's panel) calls it after the edit, so that the solid is put at its
    // new place rather than swept there through the cloth.
    void attach(Cloth& cloth) final;
    void resolve(const StepContext& context, Cloth& cloth) final;
    // At the end time of the last substep (time 0 before the first), with the placement as
    // the parameters say now.
    Real signedDistance(const Vec3& p) const final;
    std::uint64_t renderRevision() const final;
    RenderMesh renderMesh() const final;
    // Stateful: the pose at the end of the last substep, which the next substep starts from.
    std::shared_ptr<const ComponentState> saveState(
        const std::shared_ptr<const ComponentState>& previous) const override;
    void restoreState(const ComponentState& state) override;

    const ContactResponse& response() const { return response_; }
    const RigidMotion& motion() const { return motion_; }
    // Where the solid is: the placement at `time` moved by the motion up to `time`.
    Eigen::Isometry3d poseAt(double time) const;

protected:
    // The shape, in the solid's own frame.
    //
    // Throws a ParameterError for parameters that make no shape (a negative radius).
    virtual void checkShape() const {}
    // From the collider's own parameters: its frame in the world at time 0. Rigid only; a
    // shape that scales applies the scale in its own frame.
    virtual Eigen::Isometry3d placement() const { return Eigen::Isometry3d::Identity(); }
    // The nearest surface point to p when p is inside the solid or closer to its surface
    // than `within` (m); nothing otherwise.
    virtual std::optional<SurfacePoint> nearest(const Vec3& p, Real within) const = 0;
    // The first point at which the straight path from `from` to `to` enters the solid (or
    // passes through an open surface), with the normal on the side of `from`; nothing when
    // it does not. A path that starts inside a closed solid does not enter it.
    virtual std::optional<SurfacePoint> firstCrossing(const Vec3& from, const Vec3& to) const = 0;
    // Where the report's rule stops a particle at p (`response: stop`): the point it is put
    // at, or nothing when the rule leaves it alone. By default a particle inside the solid is
    // put on the nearest surface point.
    virtual std::optional<Vec3> stopAt(const Vec3& p) const;
    // The surface to draw, in the solid's own frame.
    virtual RenderMesh localRenderMesh() const = 0;
    // The solid's sharp edges and corners, in its own frame, for contact with the cloth's
    // edges and triangles; nothing (the default) for a smooth solid, whose contact per
    // particle is enough. Called after checkShape(), before each substep's contact: a shape
    // whose parameters changed returns its features as they now are.
    virtual const SharpFeatures* sharpFeatures() const { return nullptr; }

private:
    // The pose at the end of the last substep, or at time 0 before the first.
    Eigen::Isometry3d currentPose() const;
    void contact(const StepContext& context, Cloth& cloth, const Eigen::Isometry3d& start,
                 const Eigen::Isometry3d& end);
    void stop(Cloth& cloth, const Eigen::Isometry3d& start, const Eigen::Isometry3d& end,
              Real dt) const;

    ContactResponse response_;
    RigidMotion motion_;
    // The pose at the end of the last substep resolved, and that substep's end time: the
    // start pose of the next one.
    std::optional<Eigen::Isometry3d> pose_;
    double poseTime_ = 0;
    std::uint64_t poseChanges_ = 0;
    std::unique_ptr<FeatureContact> features_;  // the contact with the sharp features
};

}  // namespace weft
