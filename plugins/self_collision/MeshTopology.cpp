#include "MeshTopology.h"

#include <algorithm>

namespace weft::self_collision {

std::uint64_t MeshTopology::fingerprint(const TriangleArrays& triangles) {
    // FNV-1a over the indices: about a microsecond per thousand triangles.
    std::uint64_t hash = 14695981039346656037ull;
    for (const auto& t : triangles.v)
        for (Index p : t) hash = (hash ^ std::uint64_t(std::uint32_t(p))) * 1099511628211ull;
    return hash;
}

void MeshTopology::clear() {
    derived_ = false;
    triangles_.clear();
    edges_.clear();
    vertices_.clear();
}

bool MeshTopology::update(const Cloth& cloth, bool compareIndices) {
    const bool sameCounts =
        derived_ && particles_ == cloth.particleCount() && triangleCount_ == cloth.triangles.size();
    if (sameCounts && !compareIndices) return false;
    const std::uint64_t print = fingerprint(cloth.triangles);
    if (sameCounts && fingerprint_ == print) return false;
    derived_ = true;
    particles_ = cloth.particleCount();
    triangleCount_ = cloth.triangles.size();
    fingerprint_ = print;

    triangles_.clear();
    edges_.clear();
    std::vector<char> used(particles_, 0);
    for (const auto& t : cloth.triangles.v) {
        // A triangle with a repeated vertex has no area and no edges worth testing.
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        triangles_.push_back(t);
        for (int k = 0; k < 3; ++k) {
            const Index a = t[k], b = t[(k + 1) % 3];
            edges_.push_back({std::min(a, b), std::max(a, b)});
            used[a] = 1;
        }
    }
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    vertices_.clear();
    for (std::size_t p = 0; p < particles_; ++p)
        if (used[p]) vertices_.push_back(Index(p));
    return true;
}

}  // namespace weft::self_collision
