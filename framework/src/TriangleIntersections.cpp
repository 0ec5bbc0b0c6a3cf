// The exact triangle-triangle test, decided on orientation signs alone (in the manner of
// Möller's and Guigue and Devillers' tests: reject on the planes first, then look at edges).
//
// Two closed triangles meet exactly when an edge of one meets the other. Not coplanar, their
// common points lie on the line where the planes cross, and the part of that line inside each
// triangle is a segment whose ends lie on that triangle's edges; two such segments overlap
// only if an end of one lies inside the other, and that end is an edge point of its triangle
// inside the other triangle. Coplanar, two convex polygons meet exactly when their edges
// cross or one holds the other, and then its edges lie inside. A degenerate triangle is the
// union of its edges, so the same test covers it by asking only its edges.
//
// Coplanar questions are asked in a coordinate plane: dropping a coordinate in which the
// triangle keeps a nonzero area maps its plane one to one, so points meet there exactly when
// they meet in space. Which coordinate to drop is itself decided by exact signs.

#include <weft/TriangleIntersections.h>

#include <weft/ExactPredicates.h>

#include <algorithm>
#include <array>

namespace weft {

namespace {

using Corners = std::array<Vec3, 3>;

// Seeing a point along one coordinate axis: the other two coordinates, in cyclic order.
Vec2 project(const Vec3& p, int droppedAxis) {
    return Vec2(p[(droppedAxis + 1) % 3], p[(droppedAxis + 2) % 3]);
}

// The first axis along which the triangle keeps a nonzero area, or -1 for a degenerate
// triangle (the three areas are the components of its normal, all zero only if it is flat).
int areaKeepingAxis(const Corners& t) {
    for (int axis = 0; axis < 3; ++axis)
        if (orient2d(project(t[0], axis), project(t[1], axis), project(t[2], axis)) != 0)
            return axis;
    return -1;
}

bool bothStrictlyOnOneSide(int s, int t) { return s * t > 0; }

bool allStrictlyOnOneSide(const std::array<int, 3>& s) {
    return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0);
}

// Signs with both a positive and a negative one: something passes between them.
bool disagree(int s, int t, int u) {
    const bool positive = s > 0 || t > 0 || u > 0, negative = s < 0 || t < 0 || u < 0;
    return positive && negative;
}

// Closed segments pq and rs in the plane, either possibly a single point.
bool segmentsIntersect2d(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
    const int rSide = orient2d(p, q, r), sSide = orient2d(p, q, s);
    const int pSide = orient2d(r, s, p), qSide = orient2d(r, s, q);
    // One segment entirely on one side of the other's line.
    if (bothStrictlyOnOneSide(rSide, sSide) || bothStrictlyOnOneSide(pSide, qSide)) return false;
    if (rSide == 0 && sSide == 0 && pSide == 0 && qSide == 0) {
        // All on one line (or points): they meet when their extents overlap along both axes,
        // and along the line that is the same thing.
        for (int axis = 0; axis < 2; ++axis) {
            const auto [pqMin, pqMax] = std::minmax(p[axis], q[axis]);
            const auto [rsMin, rsMax] = std::minmax(r[axis], s[axis]);
            if (pqMax < rsMin || rsMax < pqMin) return false;
        }
        return true;
    }
    // Not all on one line, and each segment reaches the other's line: neither is a point
    // (a point on the other's line would make all four signs 0), the lines cross at one
    // point, and both segments hold it.
    return true;
}

// Point p in the closed triangle abc of nonzero area.
bool pointInTriangle2d(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    return !disagree(orient2d(a, b, p), orient2d(b, c, p), orient2d(c, a, p));
}

// Closed segment pq and closed triangle t of nonzero area, seen along the axis where it keeps
// its area: p inside, or pq meeting an edge (which it does when only q is inside).
bool segmentMeetsTriangle2d(const Vec3& p3, const Vec3& q3, const Corners& t, int axis) {
    const Vec2 p = project(p3, axis), q = project(q3, axis);
    const Vec2 a = project(t[0], axis), b = project(t[1], axis), c = project(t[2], axis);
    return pointInTriangle2d(p, a, b, c) || segmentsIntersect2d(p, q, a, b) ||
           segmentsIntersect2d(p, q, b, c) || segmentsIntersect2d(p, q, c, a);
}

// Closed segments pq and rs in space. Coplanar, they meet exactly when their shadows meet
// along all three axes: along an axis that maps a plane holding them one to one, meeting
// shadows mean meeting segments, and meeting segments cast meeting shadows along every axis.
bool segmentsIntersect3d(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
    if (orient3d(p, q, r, s) != 0) return false;
    for (int axis = 0; axis < 3; ++axis)
        if (!segmentsIntersect2d(project(p, axis), project(q, axis), project(r, axis),
                                 project(s, axis)))
            return false;
    return true;
}

// Closed segment pq and closed triangle t of nonzero area that keeps it along `axis`; pSide
// and qSide are orient3d(t, p) and orient3d(t, q).
bool segmentMeetsTriangle(const Vec3& p, const Vec3& q, int pSide, int qSide, const Corners& t,
                          int axis) {
    if (bothStrictlyOnOneSide(pSide, qSide)) return false;
    if (pSide == 0 && qSide == 0) return segmentMeetsTriangle2d(p, q, t, axis);
    // pq crosses or touches the plane at one point (p != q here, or both sides would be
    // equal). That point lies in the triangle unless the line pq passes on opposite sides
    // of two of its edges.
    return !disagree(orient3d(p, q, t[0], t[1]), orient3d(p, q, t[1], t[2]),
                     orient3d(p, q, t[2], t[0]));
}

// Some edge of `edges` meets triangle t of nonzero area; sides[k] = orient3d(t, edges[k]).
bool anEdgeMeetsTriangle(const Corners& edges, const std::array<int, 3>& sides, const Corners& t,
                         int axis) {
    for (int k = 0; k < 3; ++k) {
        const int next = (k + 1) % 3;
        if (segmentMeetsTriangle(edges[k], edges[next], sides[k], sides[next], t, axis))
            return true;
    }
    return false;
}

std::array<int, 3> sidesOfPlane(const Corners& plane, const Corners& points) {
    return {orient3d(plane[0], plane[1], plane[2], points[0]),
            orient3d(plane[0], plane[1], plane[2], points[1]),
            orient3d(plane[0], plane[1], plane[2], points[2])};
}

}  // namespace

bool trianglesIntersect(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                        const Vec3& b1, const Vec3& b2) {
    const Corners a{a0, a1, a2}, b{b0, b1, b2};
    // B strictly on one side of A's plane, or A of B's: apart. This settles most pairs.
    const std::array<int, 3> bSides = sidesOfPlane(a, b);
    if (allStrictlyOnOneSide(bSides)) return false;
    const std::array<int, 3> aSides = sidesOfPlane(b, a);
    if (allStrictlyOnOneSide(aSides)) return false;

    const int aAxis = areaKeepingAxis(a), bAxis = areaKeepingAxis(b);
    if (aAxis >= 0 && anEdgeMeetsTriangle(b, bSides, a, aAxis)) return true;
    if (bAxis >= 0 && anEdgeMeetsTriangle(a, aSides, b, bAxis)) return true;
    if (aAxis >= 0 || bAxis >= 0) return false;
    // Both degenerate: segments (or points) in space.
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (segmentsIntersect3d(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3])) return true;
    return false;
}

}  // namespace weft
