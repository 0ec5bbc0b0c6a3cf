#pragma once
// The sharp features of a mesh (weft::SharpFeatures), in the collider's frame: the edges
// where the surface folds by more than kSharpDegrees, outwards for a closed mesh (either way
// for an open sheet, which has two sides), the border of an open sheet, and the corners these
// edges end at. For a closed mesh whose parts overlap, the features buried inside another part
// are left out (the cloth never gets near them), as are the faces buried so: a leg's edges end
// where it goes into the table top, and the top's edges are whole.

#include "PseudoNormals.h"
#include "TriangleBvh.h"

#include <weft/SharpFeatures.h>

#include <functional>

namespace weft::mesh {

// Flatter edges need no contact of their own: a cloth edge 10 cm long lying across one, its
// ends `thickness` from the two faces, comes less than 1 mm closer to it.
inline constexpr double kSharpDegrees = 2;

// `inside`, for a closed mesh whose parts may overlap, tells whether a point is inside the
// solid; empty otherwise.
SharpFeatures meshFeatures(const TriangleBvh& bvh, const PseudoNormals& normals, bool closed,
                           const std::function<bool(const Vec3&)>& inside);

}  // namespace weft::mesh
