#include "FeatureContact.h"

#include <weft/Cloth.h>
#include <weft/Parallel.h>
#include <weft/SurfaceCollider.h>

#include <limits>

namespace weft {

namespace {

Vec3 apply(const Eigen::Isometry3d& pose, const Vec3& p) {
    return (pose * p.cast<double>()).cast<Real>();
}

// The velocity of the solid's point `local` over a substep of length dt that took the solid
// from pose `start` to pose `end`.
Vec3 surfaceVelocity(const Eigen::Isometry3d& start, const Eigen::Isometry3d& end,
                     const Vec3& local, Real dt) {
    const Eigen::Vector3d p = local.cast<double>();
    return ((end * p - start * p) / double(dt)).cast<Real>();
}

// Substeps that start within this of the last one's end continue it (times are sums of
// substep lengths in double, which need not add up exactly).
constexpr double kSameTime = 1e-9;

}  // namespace

SurfaceCollider::SurfaceCollider(const std::string& stopHelp)
    : features_(std::make_unique<FeatureContact>()) {
    response_.declare(params(), stopHelp);
    motion_.declare(params());
}

SurfaceCollider::~SurfaceCollider() = default;

void SurfaceCollider::attach(Cloth&) {
    response_.check();
    checkShape();
    pose_.reset();
    ++poseChanges_;
}

Eigen::Isometry3d SurfaceCollider::poseAt(double time) const {
    return motion_.at(time) * placement();
}

std::optional<Vec3> SurfaceCollider::stopAt(const Vec3& p) const {
    const std::optional<SurfacePoint> surface = nearest(p, 0);
    if (!surface || !(surface->distance < 0)) return std::nullopt;
    return surface->point;
}

void SurfaceCollider::resolve(const StepContext& context, Cloth& cloth) {
    // Parameters may change between steps (the editor, a track): a shape they no longer
    // make stops the run here, naming the parameter, rather than colliding with nonsense.
    checkShape();
    const bool continues = pose_ && std::abs(poseTime_ - context.time) < kSameTime;
    const Eigen::Isometry3d start = continues ? *pose_ : poseAt(context.time);
    const double endTime = context.time + double(context.dt);
    const Eigen::Isometry3d end = poseAt(endTime);
    if (!pose_ || !pose_->isApprox(end, 0)) ++poseChanges_;
    pose_ = end;
    poseTime_ = endTime;
    if (response_.kind == ContactResponse::Kind::Stop)
        stop(cloth, start, end, context.dt);
    else
        contact(context, cloth, start, end);
}

void SurfaceCollider::contact(const StepContext& context, Cloth& cloth,
                              const Eigen::Isometry3d& start, const Eigen::Isometry3d& end) {
    const Eigen::Isometry3d toStart = start.inverse();
    const Eigen::Isometry3d toEnd = end.inverse();
    const Real h = static_cast<Real>(response_.thickness);
    const Real mu = static_cast<Real>(response_.mu);
    const Real e = static_cast<Real>(response_.restitution);
    const Real dt = context.dt;
    const bool paths = context.startPositions.size() == cloth.particleCount();
    const Eigen::Matrix3d turn = end.linear();
    parallelFor(
        context.threads, cloth.particleCount(),
        [&](std::size_t begin, std::size_t stopIndex) {
            for (std::size_t p = begin; p < stopIndex; ++p) {
                if (cloth.invMass[p] == Real(0)) continue;
                const Vec3 to = apply(toEnd, cloth.x[p]);
                std::optional<SurfacePoint> touch;
                if (paths) touch = firstCrossing(apply(toStart, context.startPositions[p]), to);
                if (!touch) {
                    touch = nearest(to, h);
                    if (!touch || !(touch->distance < h)) continue;
                }
                cloth.x[p] = apply(end, touch->point + h * touch->normal);
                const Vec3 n = (turn * touch->normal.cast<double>()).cast<Real>();
                const Vec3 carried = surfaceVelocity(start, end, touch->point, dt);
                Vec3 relative = cloth.v[p] - carried;
                respondToContact(cloth.x[p], relative, n, mu, e, dt);
                cloth.v[p] = relative + carried;
            }
        },
        kParticleLoopGrain);

    const SharpFeatures* sharp = sharpFeatures();
    if (!sharp || sharp->empty()) return;
    const FeatureContact::Settings settings{h, mu, e, dt, context.threads};
    features_->resolve(*sharp, cloth, start, end, settings, [this](const Vec3& p) {
        const std::optional<SurfacePoint> surface = nearest(p, 0);
        return surface && surface->distance < 0;
    });
}

void SurfaceCollider::stop(Cloth& cloth, const Eigen::Isometry3d& start,
                           const Eigen::Isometry3d& end, Real dt) const {
    const Eigen::Isometry3d toEnd = end.inverse();
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        const Vec3 local = apply(toEnd, cloth.x[p]);
        const std::optional<Vec3> at = stopAt(local);
        if (!at) continue;
        // A rule that stops the particle where it is keeps its position exactly, not as
        // rounded by the way to the solid's frame and back.
        if (*at != local) cloth.x[p] = apply(end, *at);
        cloth.v[p] = surfaceVelocity(start, end, *at, dt);  // 0 for a solid at rest
        cloth.force[p].setZero();
    }
}

Eigen::Isometry3d SurfaceCollider::currentPose() const {
    // From the parameters as they are now, at the time of the last substep: a placement edited
    // while the simulation is paused shows, and is measured, where it was put.
    return poseAt(pose_ ? poseTime_ : 0.0);
}

Real SurfaceCollider::signedDistance(const Vec3& p) const {
    const Eigen::Isometry3d pose = currentPose();
    const std::optional<SurfacePoint> surface =
        nearest(apply(pose.inverse(), p), std::numeric_limits<Real>::infinity());
    return surface ? surface->distance : std::numeric_limits<Real>::infinity();
}

std::uint64_t SurfaceCollider::renderRevision() const {
    // Both counters only grow, so their sum changes whenever either does.
    return params().revision() + poseChanges_;
}

RenderMesh SurfaceCollider::renderMesh() const {
    RenderMesh mesh;
    try {
        mesh = localRenderMesh();
    } catch (const std::exception&) {
        return {};  // nothing sensible to draw; attach() reports the error
    }
    const Eigen::Isometry3d pose = currentPose();
    const Eigen::Matrix3d turn = pose.linear();
    for (Vec3& p : mesh.positions) p = apply(pose, p);
    for (Vec3& n : mesh.normals) n = (turn * n.cast<double>()).cast<Real>();
    return mesh;
}

namespace {

struct PoseState final : ComponentState {
    std::optional<Eigen::Isometry3d> pose;
    double time = 0;
    std::size_t bytes() const override { return sizeof(*this); }
};

}  // namespace

std::shared_ptr<const ComponentState> SurfaceCollider::saveState(
    const std::shared_ptr<const ComponentState>& previous) const {
    // A solid at rest keeps its pose; only the time moves on. Shared while both are the same.
    if (const auto* before = dynamic_cast<const PoseState*>(previous.get());
        before && before->time == poseTime_ && before->pose.has_value() == pose_.has_value() &&
        (!pose_ || before->pose->matrix() == pose_->matrix()))
        return previous;
    auto state = std::make_shared<PoseState>();
    state->pose = pose_;
    state->time = poseTime_;
    return state;
}

void SurfaceCollider::restoreState(const ComponentState& state) {
    const auto* saved = dynamic_cast<const PoseState*>(&state);
    if (!saved) return;
    pose_ = saved->pose;
    poseTime_ = saved->time;
    ++poseChanges_;
}

}  // namespace weft
