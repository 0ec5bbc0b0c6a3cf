#pragma once
// The cloth: particle state and topology, laid out as structure of arrays for the hot loops.
//
// Components receive the whole Cloth and loop over its arrays; nothing here is virtual and
// nothing is per-particle objects. Inverse mass 0 marks a pinned particle (the seed's
// "mass 0"): it never moves under forces. `mass` keeps every particle's own mass so that a
// released pin gets it back.

#include <weft/Types.h>
#include <weft/VertexGroups.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace weft {

enum class SpringKind : std::uint8_t { Structural = 0, Shear = 1, Bend = 2 };

const char* springKindName(SpringKind kind);

// Springs as parallel arrays. Removal swaps the last spring into the hole: O(1) and no
// reallocation, so tearing can remove springs inside a step. Spring order is therefore not
// stable across removals; nothing may keep a spring index across a step.
struct SpringArrays {
    std::vector<Index> i, j;
    std::vector<Real> restLength, stiffness, damping;
    std::vector<SpringKind> kind;

    std::size_t size() const { return i.size(); }
    bool empty() const { return i.empty(); }
    void reserve(std::size_t n);
    void clear();
    void add(Index a, Index b, Real rest, Real k, Real c, SpringKind springKind);
    void remove(std::size_t s);

    // A stamp of the topology (which particles each spring joins, in which order), for
    // components that cache something derived from it (a per-particle spring adjacency).
    // add(), remove() and clear() give it a value never used before in this process, and a
    // copy keeps it along with the springs, so a cache built for (size(), topologyRevision())
    // is valid exactly while both still match. Code that writes `i` or `j` directly calls
    // touchTopology(). Rest lengths, stiffness and damping may change without it.
    std::uint64_t topologyRevision() const { return topologyRevision_; }
    void touchTopology();

private:
    std::uint64_t topologyRevision_ = 0;
};

// Triangles by vertex index, counter-clockwise seen from the front. Same removal rule.
//
// A mesh file may give one vertex several texture coordinates (a seam: the corners of the
// triangles on either side carry different uvs). The particle stays one, so that the cloth
// is not cut there; the corners keep their own uvs in `cornerUV`, which drawing and export
// read (TexturedSurface.h). Empty when every corner takes its particle's uv; otherwise one
// entry per triangle, and triangles are added with theirs.
struct TriangleArrays {
    std::vector<std::array<Index, 3>> v;
    std::vector<std::array<Vec2, 3>> cornerUV;

    std::size_t size() const { return v.size(); }
    bool empty() const { return v.empty(); }
    void clear() {
        v.clear();
        cornerUV.clear();
    }
    void add(Index a, Index b, Index c) { v.push_back({a, b, c}); }
    void add(Index a, Index b, Index c, const std::array<Vec2, 3>& uvs) {
        v.push_back({a, b, c});
        cornerUV.push_back(uvs);
    }
    void remove(std::size_t t);
};

struct Cloth {
    // Per particle.
    std::vector<Vec3> x;        // position, m
    std::vector<Vec3> v;        // velocity, m/s
    std::vector<Vec3> force;    // accumulated force, N (cleared before each evaluation)
    std::vector<Vec3> restX;    // position as built, m
    std::vector<Vec2> uv;       // texture coordinate
    std::vector<Real> mass;     // the particle's own mass, kg (kept while pinned)
    std::vector<Real> invMass;  // 1/mass, or 0 when pinned

    // Acceleration applied to every free particle on top of force/mass: the seed applies
    // gravity as a = f/m + g, so gravity accumulates here rather than into `force`.
    Vec3 acceleration = Vec3::Zero();

    SpringArrays springs;
    TriangleArrays triangles;

    // Springs removed since the cloth was built (tearing).
    std::size_t removedSprings = 0;

    // Set by the grid builder (0 otherwise), so that selectors such as "the top corners"
    // can name grid vertices: vertex (row, col) is row * gridCols + col.
    int gridRows = 0;
    int gridCols = 0;

    // Named sets of particles and per-particle colours from the mesh file (OBJ groups and
    // objects, vertex colours), for pinning by name or colour. Empty for a grid, and
    // `color` is empty when the file has no vertex colours.
    std::vector<VertexGroup> groups;
    std::vector<Vec3> color;

    std::size_t particleCount() const { return x.size(); }

    // Sizes every per-particle array for n particles: zero velocity and force, unit mass.
    void resize(std::size_t n);
    // Adds a particle at p with mass m (kg) and texture coordinate t; returns its index.
    Index addParticle(const Vec3& p, Real m, const Vec2& t = Vec2::Zero());

    void clearForces();  // force = 0 and acceleration = 0

    bool isPinned(Index p) const { return invMass[p] == Real(0); }
    void pin(Index p) {
        invMass[p] = 0;
        v[p].setZero();
    }
    void unpin(Index p) { invMass[p] = mass[p] > 0 ? Real(1) / mass[p] : Real(0); }

    // Removes spring s, counting it as torn.
    void removeSpring(std::size_t s);

    // Current length over rest length minus one for spring s.
    Real strain(std::size_t s) const;

    // Checks array sizes and index ranges; returns an empty string or what is wrong.
    std::string checkConsistency() const;
};

// Smooth per-vertex normals: the area-weighted sum of incident triangle normals, normalised
// (a vertex without triangles gets +z).
std::vector<Vec3> vertexNormals(const Cloth& cloth);

}  // namespace weft
