#include "ClosedSurface.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace weft::pressure {

namespace {

struct DirectedEdge {
    Index from, to;
    // The undirected edge it lies on, for sorting both directions next to each other.
    std::uint64_t key() const {
        const auto low = std::uint32_t(std::min(from, to)),
                   high = std::uint32_t(std::max(from, to));
        return (std::uint64_t(low) << 32) | high;
    }
};

std::string edgeText(const DirectedEdge& e) {
    return "particles " + std::to_string(std::min(e.from, e.to)) + " and " +
           std::to_string(std::max(e.from, e.to));
}

std::string plural(std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

std::string closedSurfaceProblem(const TriangleArrays& triangles) {
    if (triangles.empty()) return "the cloth has no triangles, so it encloses no volume";
    std::vector<DirectedEdge> edges;
    edges.reserve(3 * triangles.size());
    for (const auto& t : triangles.v)
        for (int e = 0; e < 3; ++e) edges.push_back({t[e], t[(e + 1) % 3]});
    std::sort(edges.begin(), edges.end(), [](const DirectedEdge& a, const DirectedEdge& b) {
        return a.key() != b.key() ? a.key() < b.key() : a.from < b.from;
    });

    std::size_t open = 0, crowded = 0, misturned = 0;
    const DirectedEdge *firstOpen = nullptr, *firstCrowded = nullptr, *firstMisturned = nullptr;
    for (std::size_t begin = 0; begin < edges.size();) {
        std::size_t end = begin + 1;
        while (end < edges.size() && edges[end].key() == edges[begin].key()) ++end;
        const std::size_t sharing = end - begin;
        if (sharing == 1) {
            if (open++ == 0) firstOpen = &edges[begin];
        } else if (sharing > 2) {
            if (crowded++ == 0) firstCrowded = &edges[begin];
        } else if (edges[begin].from == edges[begin + 1].from) {
            // Both triangles run along the edge the same way: one of them is turned over.
            if (misturned++ == 0) firstMisturned = &edges[begin];
        }
        begin = end;
    }
    if (open > 0)
        return "the cloth is not a closed surface: " + plural(open, "edge") +
               " border a single triangle (the first joins " + edgeText(*firstOpen) +
               "); pressure needs a closed mesh, such as two sheets sewn at their edges";
    if (crowded > 0)
        return "the cloth is not a closed surface: " + plural(crowded, "edge") +
               " are shared by more than two triangles (the first joins " +
               edgeText(*firstCrowded) + ")";
    if (misturned > 0)
        return "the cloth's triangles are not oriented consistently: " + plural(misturned, "edge") +
               " are run along the same way by both of their "
               "triangles (the first joins " +
               edgeText(*firstMisturned) +
               "); turn the faces of the mesh so that they all face out";
    return {};
}

double signedVolume(const Cloth& cloth) {
    if (cloth.particleCount() == 0) return 0;
    const Vec3d origin = cloth.x[0].cast<double>();
    double sixTimes = 0;
    for (const auto& [a, b, c] : cloth.triangles.v) {
        const Vec3d xa = cloth.x[a].cast<double>() - origin,
                    xb = cloth.x[b].cast<double>() - origin,
                    xc = cloth.x[c].cast<double>() - origin;
        sixTimes += xa.dot(xb.cross(xc));
    }
    return sixTimes / 6;
}

}  // namespace weft::pressure
