#include "CameraFraming.h"

#include <cmath>

namespace weft::editor {

void Bounds::extend(const Vec3& p) {
    if (!p.allFinite()) return;
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
}

Bounds clothBounds(const ClothFrame& frame) {
    Bounds b;
    for (const Vec3& p : frame.positions) b.extend(p);
    return b;
}

Bounds sceneBounds(const ClothFrame& frame) {
    Bounds b = clothBounds(frame);
    for (const auto& mesh : frame.surfaces)
        if (mesh && mesh->surface == RenderMesh::Surface::Solid)
            for (const Vec3& p : mesh->positions) b.extend(p);
    return b;
}

std::optional<float> groundHeight(const ClothFrame& frame) {
    std::optional<float> highest;
    for (const auto& mesh : frame.surfaces) {
        if (!mesh || mesh->surface != RenderMesh::Surface::Ground || mesh->positions.empty() ||
            mesh->normals.empty())
            continue;
        if (mesh->normals.front().normalized().y() < 0.999f) continue;  // not horizontal
        const float y = mesh->positions.front().y();
        if (std::isfinite(y) && (!highest || y > *highest)) highest = y;
    }
    return highest;
}

bool frameScene(OrbitCamera& camera, const ClothFrame& frame) {
    const Bounds bounds = sceneBounds(frame);
    if (!bounds.valid()) return false;
    camera.setGround(std::nullopt);
    camera.setAngles(OrbitCamera::kDefaultYaw, OrbitCamera::kDefaultPitch);
    camera.frame(bounds.min, bounds.max);
    camera.setGround(groundHeight(frame));
    return true;
}

void followCloth(OrbitCamera& camera, const ClothFrame& frame) {
    const Bounds bounds = clothBounds(frame);
    if (bounds.valid()) camera.setTarget(bounds.centre());
}

}  // namespace weft::editor
