#pragma once
// The cloth's surface as a textured mesh is drawn and exported: where a seam gives one
// particle several texture coordinates (TriangleArrays::cornerUV), that particle becomes one
// surface vertex per distinct uv, so that each side keeps its own. Point caches and the
// simulation keep the particles whole; only formats that carry texture coordinates per
// vertex (glTF, USD's vertex data) need the split.

#include <weft/Cloth.h>

#include <array>
#include <cstdint>
#include <vector>

namespace weft {

struct TexturedSurface {
    std::vector<Index> particle;  // per surface vertex: the particle it shows
    std::vector<Vec2> uv;         // per surface vertex
    std::vector<std::array<std::uint32_t, 3>> triangles;  // by surface vertex, as the cloth's

    std::size_t vertexCount() const { return particle.size(); }
};

// Surface vertices are numbered in particle order, a particle's uvs in the order its corners
// are met: without seams, surface vertex k is particle k. Particles that no triangle uses are
// left out only when the cloth has seams (then nothing could be numbered like the particles).
TexturedSurface texturedSurface(const Cloth& cloth);
// One surface vertex per particle, with the particle's uv, whatever the corners carry: for
// formats that keep uvs per face corner beside the particles (USD).
TexturedSurface particleSurface(const Cloth& cloth);

// The uv of corner k of triangle t.
inline const Vec2& cornerUV(const Cloth& cloth, std::size_t t, int k) {
    return cloth.triangles.cornerUV.empty() ? cloth.uv[std::size_t(cloth.triangles.v[t][k])]
                                            : cloth.triangles.cornerUV[t][k];
}

}  // namespace weft
