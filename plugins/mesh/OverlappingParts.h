#pragma once
// Whether the pseudo-normals of a closed mesh tell its inside (PseudoNormals.h). They do when
// its surface is a set of parts that pass neither through each other nor through themselves:
// every edge joins exactly two triangles, one each way, no two triangles that share no corner
// meet (touching included), and no part lies inside another. Otherwise (parts that overlap,
// share a face or nest, such as a modeller's table whose legs go into its top) only the
// winding number (WindingNumber.h) does.

#include "PseudoNormals.h"
#include "TriangleBvh.h"
#include "WindingNumber.h"

namespace weft::mesh {

// `manifold`: every edge of the mesh is used once in each direction.
bool pseudoNormalsTellInside(const TriangleBvh& bvh, const PseudoNormals& normals,
                             const WindingNumber& winding, bool manifold);

}  // namespace weft::mesh
