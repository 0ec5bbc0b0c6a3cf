#include <weft/TexturedSurface.h>

namespace weft {

TexturedSurface particleSurface(const Cloth& cloth) {
    TexturedSurface surface;
    const std::size_t n = cloth.particleCount();
    surface.particle.resize(n);
    for (std::size_t p = 0; p < n; ++p) surface.particle[p] = Index(p);
    surface.uv = cloth.uv;
    surface.triangles.reserve(cloth.triangles.size());
    for (const auto& t : cloth.triangles.v)
        surface.triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]),
                                     std::uint32_t(t[2])});
    return surface;
}

TexturedSurface texturedSurface(const Cloth& cloth) {
    if (cloth.triangles.cornerUV.empty()) return particleSurface(cloth);
    TexturedSurface surface;
    const std::size_t n = cloth.particleCount();
    // The distinct uvs of each particle, by first use; then numbered in particle order.
    std::vector<std::vector<Vec2>> uvs(n);
    auto slot = [&](Index p, const Vec2& uv) {
        auto& list = uvs[std::size_t(p)];
        for (std::size_t k = 0; k < list.size(); ++k)
            if (list[k] == uv) return k;
        list.push_back(uv);
        return list.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> slots(cloth.triangles.size());
    for (std::size_t t = 0; t < cloth.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            slots[t][k] = slot(cloth.triangles.v[t][k], cornerUV(cloth, t, k));
    std::vector<std::uint32_t> first(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
        first[p] = std::uint32_t(surface.particle.size());
        for (const Vec2& uv : uvs[p]) {
            surface.particle.push_back(Index(p));
            surface.uv.push_back(uv);
        }
    }
    surface.triangles.reserve(cloth.triangles.size());
    for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
        std::array<std::uint32_t, 3> corners;
        for (int k = 0; k < 3; ++k)
            corners[k] = first[std::size_t(cloth.triangles.v[t][k])] + std::uint32_t(slots[t][k]);
        surface.triangles.push_back(corners);
    }
    return surface;
}

}  // namespace weft
