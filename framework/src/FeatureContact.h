#pragma once
// SurfaceCollider's contact between the cloth and the solid's sharp features
// (SharpFeatures.h), after the contact of each particle: each edge of the cloth is kept
// `thickness` from each sharp edge of the solid, and each triangle of the cloth that far from
// each corner.
//
// For a pair closer than the thickness, or whose cloth point is inside the solid however deep
// (the cloth already cuts through the edge), the nearest points of the two (a point of the
// cloth's edge or triangle, by its barycentric weights, and a point of the feature) give the
// direction: from the feature's point to the cloth's, or the other way when the cloth's point
// is inside, or the feature's own normal when they meet. The cloth's point is moved out to the
// thickness along it; the solid does not move, and the cloth's vertices share the move by weight
// w_i / m_i, divided by the sum of w_j^2 / m_j, so that the point moves by exactly the deficit
// (pinned vertices do not move). Its velocity relative to the solid's point then gets the response
// of a particle (respondToContact: the approaching normal velocity removed, Coulomb friction),
// shared the same way.
//
// Candidates are found in parallel through the features' hierarchy, for the cloth's edges and
// triangles with a vertex near enough to a feature to reach it (found first, by a box round
// each vertex), and kept in the order of the cloth's edges then triangles; the responses run
// one after the other in that order, each on the positions the previous ones left, so that
// the result does not depend on the number of threads.

#include "ClothEdges.h"

#include <weft/SharpFeatures.h>

#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace weft {

struct Cloth;

class FeatureContact {
public:
    struct Settings {
        Real thickness = 0;
        Real mu = 0, restitution = 0, dt = 0;
        int threads = 1;
    };
    // Whether a point of the solid's frame is inside the solid; called from the search's
    // threads at once.
    using InsideTest = std::function<bool(const Vec3&)>;

    // `start` and `end` are the solid's poses at the start and the end of the substep; the
    // cloth is where the integrator and the contact of each particle put it.
    void resolve(const SharpFeatures& features, Cloth& cloth, const Eigen::Isometry3d& start,
                 const Eigen::Isometry3d& end, const Settings& settings, const InsideTest& inside);

private:
    struct Candidate {
        std::uint32_t primitive = 0;  // a cloth edge, or edges().size() + a cloth triangle
        std::uint32_t feature = 0;    // a sharp edge for a cloth edge, a corner for a triangle
    };

    void search(const SharpFeatures& features, const Cloth& cloth, Real thickness, int threads,
                const InsideTest& inside);

    ClothEdges cloth_;
    std::vector<Vec3> local_;  // the particles in the solid's frame
    std::vector<char> near_;   // whether each one is near enough to a feature to matter
    std::vector<std::vector<Candidate>> found_;  // per part of the search
};

}  // namespace weft
