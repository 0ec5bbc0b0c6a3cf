#include "Picking.h"

#include <cmath>
#include <limits>

namespace weft::editor {

namespace {

// Normalised device coordinates of a widget pixel: x right, y up, both in [-1, 1].
Eigen::Vector2d toNdc(const Vec2& viewportSize, const Vec2& pixel) {
    return {2.0 * pixel.x() / viewportSize.x() - 1.0, 1.0 - 2.0 * pixel.y() / viewportSize.y()};
}

}  // namespace

Ray rayThroughPixel(const Mat4& viewProjection, const Vec2& viewportSize, const Vec2& pixel) {
    // In double: with the far plane 1e5 near distances away, a float inverse loses the ray's
    // direction by more than a pixel.
    const Eigen::Matrix4d inverse = viewProjection.cast<double>().inverse();
    const Eigen::Vector2d ndc = toNdc(viewportSize, pixel);
    const auto unproject = [&](double depth) {
        const Eigen::Vector4d p = inverse * Eigen::Vector4d(ndc.x(), ndc.y(), depth, 1.0);
        return Eigen::Vector3d(p.head<3>() / p.w());
    };
    const Eigen::Vector3d nearPoint = unproject(-1.0), farPoint = unproject(1.0);
    Ray ray;
    ray.origin = nearPoint.cast<Real>();
    ray.direction = (farPoint - nearPoint).normalized().cast<Real>();
    return ray;
}

std::optional<Vec2> projectToPixel(const Mat4& viewProjection, const Vec2& viewportSize,
                                   const Vec3& point) {
    const Eigen::Vector4f clip =
        viewProjection * Eigen::Vector4f(point.x(), point.y(), point.z(), 1.0f);
    if (!(clip.w() > 0)) return std::nullopt;
    const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return Vec2((x + 1.0f) / 2.0f * viewportSize.x(), (1.0f - y) / 2.0f * viewportSize.y());
}

std::optional<Index> nearestParticle(const std::vector<Vec3>& positions, const Mat4& viewProjection,
                                     const Vec2& viewportSize, const Vec2& pixel,
                                     float radiusPixels) {
    // Projections closer to each other than this count as equally close.
    constexpr float kTie = 0.5f;
    std::optional<Index> best;
    float bestDistance = std::numeric_limits<float>::infinity();
    float bestDepth = std::numeric_limits<float>::infinity();
    for (std::size_t p = 0; p < positions.size(); ++p) {
        const Vec3& x = positions[p];
        const Eigen::Vector4f clip = viewProjection * Eigen::Vector4f(x.x(), x.y(), x.z(), 1.0f);
        // Behind the eye or in front of the near plane: not on screen.
        if (!(clip.w() > 0) || clip.z() < -clip.w()) continue;
        const Vec2 screen((clip.x() / clip.w() + 1.0f) / 2.0f * viewportSize.x(),
                          (1.0f - clip.y() / clip.w()) / 2.0f * viewportSize.y());
        const float d = (screen - pixel).norm();
        if (d > radiusPixels) continue;
        const bool closer = d < bestDistance - kTie;
        const bool tieNearer = std::abs(d - bestDistance) <= kTie && clip.w() < bestDepth;
        if (!best || closer || tieNearer) {
            best = static_cast<Index>(p);
            bestDistance = d;
            bestDepth = clip.w();
        }
    }
    return best;
}

Plane dragPlane(const Vec3& grabbed, const Vec3& cameraForward) {
    return Plane{grabbed, -cameraForward.normalized()};
}

std::optional<Vec3> intersect(const Ray& ray, const Plane& plane) {
    const float denominator = ray.direction.dot(plane.normal);
    if (std::abs(denominator) < 1e-6f) return std::nullopt;
    const float t = (plane.point - ray.origin).dot(plane.normal) / denominator;
    if (t < 0) return std::nullopt;
    return ray.at(t);
}

}  // namespace weft::editor
