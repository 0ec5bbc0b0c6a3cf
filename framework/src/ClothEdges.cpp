#include "ClothEdges.h"

#include <algorithm>

namespace weft {

void ClothEdges::update(const Cloth& cloth) {
    // FNV-1a over the indices: about a microsecond per thousand triangles.
    std::uint64_t hash = 14695981039346656037ull;
    for (const auto& t : cloth.triangles.v)
        for (Index p : t) hash = (hash ^ std::uint64_t(std::uint32_t(p))) * 1099511628211ull;
    if (derived_ && particles_ == cloth.particleCount() && count_ == cloth.triangles.size() &&
        hash_ == hash)
        return;
    derived_ = true;
    particles_ = cloth.particleCount();
    count_ = cloth.triangles.size();
    hash_ = hash;
    triangles_.clear();
    edges_.clear();
    for (const auto& t : cloth.triangles.v) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        triangles_.push_back(t);
        for (int k = 0; k < 3; ++k) {
            const Index a = t[k], b = t[(k + 1) % 3];
            edges_.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
}

}  // namespace weft
