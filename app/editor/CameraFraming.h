#pragma once
// What the viewport's camera looks at: the cloth and the solids the colliders draw, framed
// together when a scene opens (so that a cloth that falls onto a sphere falls into view), the
// ground the eye stays above, and the cloth followed as it moves (View > Follow Cloth).

#include "ClothFrame.h"
#include "OrbitCamera.h"

#include <limits>
#include <optional>

namespace weft::editor {

struct Bounds {
    Vec3 min = Vec3::Constant(std::numeric_limits<Real>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<Real>::infinity());
    bool valid() const { return min.x() <= max.x(); }
    Vec3 centre() const { return (min + max) / 2; }
    void extend(const Vec3& p);
};

// The box of the cloth's finite positions.
Bounds clothBounds(const ClothFrame& frame);
// The cloth's box and the solids' (RenderMesh::Surface::Solid); grounds are unbounded and
// left out.
Bounds sceneBounds(const ClothFrame& frame);
// The height of the highest horizontal ground (a Ground surface whose normal is +y), if any.
std::optional<float> groundHeight(const ClothFrame& frame);

// A fresh camera: the default angles, aimed at the scene's bounds; the frame's ground kept
// below the eye. False when the frame has nothing to frame yet (the camera is untouched).
bool frameScene(OrbitCamera& camera, const ClothFrame& frame);
// Aims the camera at the cloth's centre, keeping its distance and angles.
void followCloth(OrbitCamera& camera, const ClothFrame& frame);

}  // namespace weft::editor
