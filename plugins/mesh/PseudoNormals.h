#pragma once
// The outward normals of a mesh's surface at every point (Bærentzen and Aanæs 2005): a face's
// own normal inside it, the normalised sum of its two faces' normals on an edge, the sum of
// the faces' normals weighted by their angles at a corner. For a closed mesh whose parts
// neither overlap nor touch, the pseudo-normal at the nearest surface point tells whether a
// point is inside; for every mesh it is the normal of a point on the surface.

#include "TriangleBvh.h"

#include <array>
#include <vector>

namespace weft::mesh {

class PseudoNormals {
public:
    PseudoNormals() = default;
    PseudoNormals(const std::vector<Vec3>& vertices,
                  const std::vector<TriangleBvh::Triangle>& triangles);

    const Vec3& face(std::size_t triangle) const { return faces_[triangle]; }
    // The normal at a nearest point: the face's, or the pseudo-normal of the edge or the
    // corner it lies on (the face's where those cancel out, as on a fin two faces thick).
    Vec3 at(const TriangleBvh::Nearest& nearest,
            const std::vector<TriangleBvh::Triangle>& triangles) const;

private:
    std::vector<Vec3> faces_, corners_;
    std::vector<std::array<Vec3, 3>> edges_;  // per triangle, edge k = corners k, k + 1
};

}  // namespace weft::mesh
