#pragma once
// A solid or a sheet made of any triangle mesh assimp reads (OBJ, PLY, STL, glTF, ...):
// `file` (relative to the scene file), placed by `scale` (applied in the file's frame), then
// `rotate` (degrees, about X, then Y, then Z: Blender's XYZ Euler), then `translate` (m).
//
// A closed mesh (every edge shared by two triangles, consistently wound) is a solid: its
// inside is where the angle-weighted pseudo-normals (Bærentzen and Aanæs 2005) say, and a
// particle that gets inside is pushed out. An open mesh (a table top, a single triangle) is a
// two-sided sheet: the particle stays on the side it came from, `thickness` away. Contact,
// friction and motion are the surface colliders' (SurfaceCollider.h).

#include "TriangleBvh.h"

#include <weft/SurfaceCollider.h>

#include <string>
#include <vector>

namespace weft::mesh {

class MeshCollider final : public SurfaceCollider {
public:
    MeshCollider();

protected:
    // Loads the file (again, when `file` or `scale` changed since the last load); throws a
    // ParameterError naming `file` for a file that is missing, empty, unreadable or holds no
    // triangles, and one naming `scale` for a zero scale.
    void checkShape() const override;
    Eigen::Isometry3d placement() const override;
    std::optional<SurfacePoint> nearest(const Vec3& p, Real within) const override;
    std::optional<SurfacePoint> firstCrossing(const Vec3& from, const Vec3& to) const override;
    // An open sheet and a solid alike: inside a closed mesh, a particle goes out the nearest way.
    RenderMesh localRenderMesh() const override;

private:
    void load() const;
    // The outward normal at a nearest point: the face's, or the pseudo-normal of the edge or
    // the corner it lies on.
    Vec3 pseudoNormal(const TriangleBvh::Nearest& at) const;

    std::string file_;
    Vec3d translate_ = Vec3d::Zero();
    Vec3d rotate_ = Vec3d::Zero();
    Vec3d scale_ = Vec3d::Ones();

    // The shape as loaded, in the collider's frame (scaled), and what it was loaded from.
    // Loading is part of checking the parameters, which const callers ask for.
    mutable TriangleBvh bvh_;
    mutable std::vector<Vec3> faceNormals_, cornerNormals_;
    mutable std::vector<std::array<Vec3, 3>> edgeNormals_;  // per triangle, edge k = corners k, k+1
    mutable bool closed_ = false;
    mutable std::string loadedFile_;
    mutable Vec3d loadedScale_ = Vec3d::Zero();
};

}  // namespace weft::mesh
