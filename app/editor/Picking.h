#pragma once
// Picking in the viewport, as plain geometry: the ray under the cursor, the particle the
// cursor points at, and the plane a grabbed particle is dragged on.
//
// Pixel coordinates are widget coordinates: (0, 0) is the top-left corner of the viewport,
// (width, height) its bottom-right corner, y pointing down, as Qt's mouse events give them.

#include "OrbitCamera.h"

#include <weft/Types.h>

#include <optional>
#include <vector>

namespace weft::editor {

struct Ray {
    Vec3 origin = Vec3::Zero();       // on the near plane
    Vec3 direction = -Vec3::UnitZ();  // unit
    Vec3 at(float t) const { return origin + t * direction; }
};

struct Plane {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();  // unit
};

// The ray from the near plane through `pixel`, for the camera whose projection * view is
// `viewProjection`, in a viewport of `viewportSize` (width, height) pixels.
Ray rayThroughPixel(const Mat4& viewProjection, const Vec2& viewportSize, const Vec2& pixel);

// Where a world point lands in the viewport, or nothing when it is behind the eye.
std::optional<Vec2> projectToPixel(const Mat4& viewProjection, const Vec2& viewportSize,
                                   const Vec3& point);

// The particle whose projection is nearest to `pixel`, if it lies within `radiusPixels`;
// of particles projecting equally close (a fold seen edge-on) the one nearer the eye.
std::optional<Index> nearestParticle(const std::vector<Vec3>& positions, const Mat4& viewProjection,
                                     const Vec2& viewportSize, const Vec2& pixel,
                                     float radiusPixels);

// The plane through the grabbed particle that faces the camera: dragging on it moves the
// particle parallel to the screen, at the depth it was grabbed at.
Plane dragPlane(const Vec3& grabbed, const Vec3& cameraForward);

// Where the ray meets the plane, or nothing when it runs parallel to it or meets it behind
// its origin.
std::optional<Vec3> intersect(const Ray& ray, const Plane& plane);

}  // namespace weft::editor
