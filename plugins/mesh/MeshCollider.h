#pragma once
// A solid or a sheet made of any triangle mesh assimp reads (OBJ, PLY, STL, glTF, ...):
// `file` (relative to the scene file), placed by `scale` (applied in the file's frame), then
// `rotate` (degrees, about X, then Y, then Z: Blender's XYZ Euler), then `translate` (m).
//
// A closed mesh (every edge used as often in one direction as in the other: one closed part or
// several, which may overlap or share faces) is a solid, and a particle that gets inside is
// pushed out. Its inside is where the angle-weighted pseudo-normals (Bærentzen and Aanæs 2005)
// say when its parts neither meet nor nest, and where the generalized winding number is at
// least 1/2 otherwise (OverlappingParts.h, WindingNumber.h). An open mesh (a table top, a
// single triangle) is a two-sided sheet: the particle stays on the side it came from,
// `thickness` away. Contact, friction and motion are the surface colliders'
// (SurfaceCollider.h), with the mesh's sharp edges and corners (MeshFeatures.h) kept that far
// from the cloth's edges and triangles too.

#include "PseudoNormals.h"
#include "TriangleBvh.h"
#include "WindingNumber.h"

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
    const SharpFeatures* sharpFeatures() const override { return &features_; }

private:
    void load() const;
    // Whether p is inside the closed mesh, by the winding number; `onSurface` for a point on
    // a face, which is inside only on a face buried in another part.
    bool windingInside(const Vec3& p, bool onSurface = false) const;
    // For p inside a closed mesh whose inside the winding number tells: the nearest surface
    // point that has the outside just beyond it, leaving out triangles buried inside another
    // part of the mesh; the nearest surface point if none is found.
    std::optional<TriangleBvh::Nearest> nearestWayOut(const Vec3& p) const;

    std::string file_;
    Vec3d translate_ = Vec3d::Zero();
    Vec3d rotate_ = Vec3d::Zero();
    Vec3d scale_ = Vec3d::Ones();

    // The shape as loaded, in the collider's frame (scaled), and what it was loaded from.
    // Loading is part of checking the parameters, which const callers ask for.
    mutable TriangleBvh bvh_;
    mutable PseudoNormals normals_;
    mutable WindingNumber winding_;  // of bvh_
    mutable SharpFeatures features_;
    mutable bool closed_ = false;
    mutable bool windingDecides_ = false;  // closed, and parts that meet or nest
    mutable Real offSurface_ = 0;          // a step off the surface, small for the mesh
    mutable std::string loadedFile_;
    mutable Vec3d loadedScale_ = Vec3d::Zero();
};

}  // namespace weft::mesh
