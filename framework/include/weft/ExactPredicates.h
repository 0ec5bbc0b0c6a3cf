#pragma once
// Exact orientation predicates on float coordinates: on which side of a plane a point lies,
// on which side of a line in a coordinate plane, without rounding error.
//
// A geometric decision that compares a rounded determinant with zero contradicts itself near
// degenerate configurations (a point found above a plane by one test and on it by another),
// and cloth is full of them: coplanar sheets, vertices resting on faces. These predicates
// return the sign of the exact determinant of the float inputs. Each first evaluates it in
// double with a bound on the rounding error, which decides all but nearly degenerate cases;
// only those are recomputed exactly, as a sum of exact products in floating-point expansions
// (Shewchuk 1997). Any finite float inputs are valid, subnormals included.

#include <weft/Types.h>

namespace weft {

// The sign (-1, 0, 1) of ((b - a) x (c - a)) . (d - a): positive when d lies on the side of the
// plane through a, b, c that the normal of the counter-clockwise triangle a, b, c points to,
// 0 when the four points are coplanar (or a, b, c collinear).
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// The sign of (b - a) x (c - a) in the plane: positive when a, b, c turn counter-clockwise,
// 0 when collinear.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace weft
