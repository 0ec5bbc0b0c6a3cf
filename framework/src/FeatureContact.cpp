#include "FeatureContact.h"

#include <weft/ClosestPoints.h>
#include <weft/Cloth.h>
#include <weft/ContactResponse.h>
#include <weft/Parallel.h>

#include <algorithm>
#include <cmath>

namespace weft {

namespace {

// Cloth edges and triangles per part of the search: a few hundred box queries.
constexpr std::size_t kSearchGrain = 2048;
// Nearer than this, the direction between the two nearest points is mostly rounding; the
// feature's normal is used instead.
constexpr double kMeet = 1e-7;
// More than the rounding of a distance in float: the particles the search passes over for
// being far are further than this beyond what their edges and triangles reach.
constexpr Real kSlack = 1e-5f;

// A point of the cloth, by up to three vertices and their weights, near a point of the solid.
struct Touch {
    Index vertex[3] = {0, 0, 0};
    double weight[3] = {0, 0, 0};
    int count = 0;
    Vec3d cloth = Vec3d::Zero();  // the cloth's point, in the solid's frame
    Vec3d solid = Vec3d::Zero();  // the feature's point
    double distance = 0;
};

Touch edgeTouch(const std::vector<Vec3>& local, const ClothEdges::Edge& edge,
                const SharpFeatures::Edge& feature) {
    const Vec3d p0 = local[edge[0]].cast<double>(), p1 = local[edge[1]].cast<double>();
    const Vec3d q0 = feature.a.cast<double>(), q1 = feature.b.cast<double>();
    const SegmentsClosest closest = closestBetweenSegments(p0, p1, q0, q1);
    Touch touch;
    touch.count = 2;
    touch.vertex[0] = edge[0];
    touch.vertex[1] = edge[1];
    touch.weight[0] = 1 - closest.s;
    touch.weight[1] = closest.s;
    touch.cloth = p0 + closest.s * (p1 - p0);
    touch.solid = q0 + closest.t * (q1 - q0);
    touch.distance = closest.distance;
    return touch;
}

Touch cornerTouch(const std::vector<Vec3>& local, const ClothEdges::Triangle& triangle,
                  const SharpFeatures::Corner& corner) {
    const Vec3d a = local[triangle[0]].cast<double>(), b = local[triangle[1]].cast<double>(),
                c = local[triangle[2]].cast<double>();
    const Vec3d m = corner.point.cast<double>();
    const PointTriangleClosest closest = closestOnTriangle(m, a, b, c);
    Touch touch;
    touch.count = 3;
    for (int k = 0; k < 3; ++k) {
        touch.vertex[k] = triangle[k];
        touch.weight[k] = closest.weight[k];
    }
    touch.cloth = closest.weight[0] * a + closest.weight[1] * b + closest.weight[2] * c;
    touch.solid = m;
    touch.distance = closest.distance;
    return touch;
}

// Whether the cloth's point of the pair is inside the solid, however deep: the cloth cuts
// through the feature. A convex feature's solid lies behind its normal, so only a point there
// may be inside; the collider tells.
bool cuts(const Touch& touch, const Vec3& normal, const FeatureContact::InsideTest& inside) {
    return touch.distance > kMeet && (touch.cloth - touch.solid).dot(normal.cast<double>()) <= 0 &&
           inside(touch.cloth.cast<Real>());
}

bool allPinned(const Cloth& cloth, const Index* vertices, int count) {
    for (int k = 0; k < count; ++k)
        if (cloth.invMass[vertices[k]] != Real(0)) return false;
    return true;
}

}  // namespace

void FeatureContact::search(const SharpFeatures& features, const Cloth& cloth, Real thickness,
                            int threads, const InsideTest& inside) {
    const auto& edges = cloth_.edges();
    const auto& triangles = cloth_.triangles();
    const std::size_t count = edges.size() + triangles.size();

    // Which particles are near a feature, as near as a cloth edge or triangle could reach from
    // them: any point of one is within 1/sqrt(3) of its longest edge of one of its vertices
    // (the circumradius of an equilateral triangle, the most there is). Most of the cloth lies
    // far from the features, and its edges and triangles need no search of their own.
    Real longestSquared = 0;
    for (const ClothEdges::Edge& e : edges)
        longestSquared = std::max(longestSquared, (local_[e[0]] - local_[e[1]]).squaredNorm());
    const Vec3 box = Vec3::Constant(thickness + std::sqrt(longestSquared / 3) + kSlack);
    near_.resize(local_.size());
    parallelFor(
        threads, local_.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p)
                near_[p] = features.anyNear(local_[p] - box, local_[p] + box);
        },
        kParticleLoopGrain);

    const int parts = partCount(threads, count, kSearchGrain);
    found_.resize(std::size_t(parts));
    for (auto& list : found_) list.clear();
    const Vec3 margin = Vec3::Constant(thickness);
    const double h = thickness;
    parallelFor(
        threads, std::size_t(parts),
        [&](std::size_t firstPart, std::size_t endPart) {
            std::vector<std::uint32_t> near;
            for (std::size_t part = firstPart; part < endPart; ++part) {
                const auto [begin, end] = partRange(count, kSearchGrain, parts, int(part));
                std::vector<Candidate>& out = found_[part];
                for (std::size_t k = begin; k < end; ++k) {
                    near.clear();
                    if (k < edges.size()) {
                        const ClothEdges::Edge& e = edges[k];
                        if (!near_[e[0]] && !near_[e[1]]) continue;
                        if (allPinned(cloth, e.data(), 2)) continue;
                        const Vec3 &a = local_[e[0]], &b = local_[e[1]];
                        features.edgesNear(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin, near);
                        for (std::uint32_t f : near) {
                            const SharpFeatures::Edge& edge = features.edges()[f];
                            const Touch touch = edgeTouch(local_, e, edge);
                            if (touch.distance < h || cuts(touch, edge.normal, inside))
                                out.push_back({std::uint32_t(k), f});
                        }
                    } else {
                        const ClothEdges::Triangle& t = triangles[k - edges.size()];
                        if (!near_[t[0]] && !near_[t[1]] && !near_[t[2]]) continue;
                        if (allPinned(cloth, t.data(), 3)) continue;
                        const Vec3 &a = local_[t[0]], &b = local_[t[1]], &c = local_[t[2]];
                        features.cornersNear(a.cwiseMin(b).cwiseMin(c) - margin,
                                             a.cwiseMax(b).cwiseMax(c) + margin, near);
                        for (std::uint32_t f : near) {
                            const SharpFeatures::Corner& corner = features.corners()[f];
                            const Touch touch = cornerTouch(local_, t, corner);
                            if (touch.distance < h || cuts(touch, corner.normal, inside))
                                out.push_back({std::uint32_t(k), f});
                        }
                    }
                }
            }
        },
        1);
}

void FeatureContact::resolve(const SharpFeatures& features, Cloth& cloth,
                             const Eigen::Isometry3d& start, const Eigen::Isometry3d& end,
                             const Settings& settings, const InsideTest& inside) {
    if (features.empty()) return;
    cloth_.update(cloth);
    const std::size_t n = cloth.particleCount();
    const Eigen::Isometry3d toEnd = end.inverse();
    local_.resize(n);
    for (std::size_t p = 0; p < n; ++p)
        local_[p] = (toEnd * cloth.x[p].cast<double>()).cast<Real>();
    search(features, cloth, settings.thickness, settings.threads, inside);

    const double h = settings.thickness;
    const Eigen::Matrix3d turn = end.linear();
    const auto& edges = cloth_.edges();
    const auto& triangles = cloth_.triangles();
    for (const auto& list : found_)
        for (const Candidate& candidate : list) {
            // Again, on the positions the responses before this one left.
            Touch touch;
            Vec3 featureNormal;
            if (candidate.primitive < edges.size()) {
                const SharpFeatures::Edge& edge = features.edges()[candidate.feature];
                touch = edgeTouch(local_, edges[candidate.primitive], edge);
                featureNormal = edge.normal;
            } else {
                const SharpFeatures::Corner& corner = features.corners()[candidate.feature];
                touch = cornerTouch(local_, triangles[candidate.primitive - edges.size()], corner);
                featureNormal = corner.normal;
            }
            // A cloth point inside the solid goes out through the feature, to its far side.
            const bool through = cuts(touch, featureNormal, inside);
            if (!through && !(touch.distance < h)) continue;
            Vec3d normal = featureNormal.cast<double>();
            double deficit = h;
            if (touch.distance > kMeet) {
                const Vec3d away = (touch.cloth - touch.solid) / touch.distance;
                normal = through ? Vec3d(-away) : away;
                deficit = through ? h + touch.distance : h - touch.distance;
            }
            double share = 0;  // the sum of w_j^2 / m_j
            for (int k = 0; k < touch.count; ++k)
                share += touch.weight[k] * touch.weight[k] * cloth.invMass[touch.vertex[k]];
            if (!(share > 0)) continue;

            // The velocity of the cloth's point relative to the solid's, and its response.
            const Vec3 n = (turn * normal).cast<Real>();
            const Eigen::Vector3d solidPoint = touch.solid;
            const Vec3 carried =
                ((end * solidPoint - start * solidPoint) / double(settings.dt)).cast<Real>();
            Vec3 velocity = Vec3::Zero();
            for (int k = 0; k < touch.count; ++k)
                velocity += Real(touch.weight[k]) * cloth.v[touch.vertex[k]];
            const Vec3 relative = velocity - carried;
            Vec3 responded = relative, slide = Vec3::Zero();
            respondToContact(slide, responded, n, settings.mu, settings.restitution, settings.dt);
            const Vec3d move = deficit * normal + turn.transpose() * slide.cast<double>();
            const Vec3 change = responded - relative;

            for (int k = 0; k < touch.count; ++k) {
                const Index p = touch.vertex[k];
                const double factor = touch.weight[k] * cloth.invMass[p] / share;
                if (factor == 0) continue;
                local_[p] = (local_[p].cast<double>() + factor * move).cast<Real>();
                cloth.x[p] = (end * local_[p].cast<double>()).cast<Real>();
                cloth.v[p] += Real(factor) * change;
            }
        }
}

}  // namespace weft
