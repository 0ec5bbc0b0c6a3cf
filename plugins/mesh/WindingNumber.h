#pragma once
// The generalized winding number of a triangle mesh at a point (Jacobson, Kavan and
// Sorkine-Hornung 2013, "Robust Inside-Outside Segmentation using Generalized Winding
// Numbers"): the signed solid angle the triangles subtend at the point, over 4 pi. For a closed
// mesh it is the number of times the surface winds round the point: 0 outside, 1 inside one
// part, 2 where two overlapping parts are both around it, whatever the parts' overlaps,
// shared faces or nesting; inside is where it is at least 1/2.
//
// For a closed mesh it is also the signed count of the surface's crossings along any ray from
// the point (+1 where the ray leaves through a face, -1 where it enters), which at() counts
// through the mesh's hierarchy: exact, and far cheaper than the solid angles. Where the ray
// grazes an edge or a corner, or the point is on the surface, the count means nothing, and
// at() sums the solid angles instead, through the same hierarchy, as Barill et al. 2018
// ("Fast Winding Numbers for Soups and Clouds") do: a node far from the point (further than
// kFar times its radius from its centre) counts as one dipole, its triangles' area-weighted
// normals summed at their area-weighted centre; the triangles of near leaves count exactly
// (Van Oosterom and Strackee's solid angle). In double.

#include "TriangleBvh.h"

#include <optional>
#include <vector>

namespace weft::mesh {

class WindingNumber {
public:
    WindingNumber() = default;
    // Summarises each node of the hierarchy; `bvh` must outlive the winding number and not
    // change.
    explicit WindingNumber(const TriangleBvh& bvh);

    // The winding number of the closed mesh at p.
    double at(const Vec3& p) const;
    // Whether p is inside the closed mesh: a winding number of at least 1/2.
    bool inside(const Vec3& p) const { return at(p) >= 0.5; }
    // The sum of the solid angles over 4 pi, through the hierarchy (any mesh).
    double generalized(const Vec3& p) const;

private:
    // The signed count of crossings along a fixed ray from p, or nothing where the ray grazes
    // an edge, a corner or a face's plane, or starts on the surface.
    std::optional<int> alongRay(const Vec3d& p) const;
    struct Summary {
        Vec3d centre = Vec3d::Zero();
        Vec3d areaNormal = Vec3d::Zero();  // the sum of the triangles' area-weighted normals
        double radius = 0;                 // of the ball about the centre holding every vertex
    };

    double triangleAngle(std::size_t triangle, const Vec3d& p) const;

    const TriangleBvh* bvh_ = nullptr;
    std::vector<Summary> summaries_;  // per node of the hierarchy
};

}  // namespace weft::mesh
