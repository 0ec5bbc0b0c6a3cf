#pragma once
// Closest points between the primitives of triangles, in double: a point and a triangle, two
// segments. Self-collision evaluates them between parts of the cloth, the mesh collider
// between a particle and the mesh's triangles.

#include <weft/Types.h>

namespace weft {

// The point of triangle (a, b, c) nearest to p is weight[0] a + weight[1] b + weight[2] c.
struct PointTriangleClosest {
    double distance = 0;
    double weight[3] = {0, 0, 0};
};
PointTriangleClosest closestOnTriangle(const Vec3d& p, const Vec3d& a, const Vec3d& b,
                                       const Vec3d& c);

// The nearest points of segments p0-p1 and q0-q1 are p0 + s (p1 - p0) and q0 + t (q1 - q0).
struct SegmentsClosest {
    double distance = 0;
    double s = 0, t = 0;
};
SegmentsClosest closestBetweenSegments(const Vec3d& p0, const Vec3d& p1, const Vec3d& q0,
                                       const Vec3d& q1);

}  // namespace weft
