// How much memory a cloth takes, so that a grid or a mesh cloth too large for the machine is
// refused with its size before its springs are allocated (MemoryBudget.h).

#include <weft/ClothBuilder.h>

#include <algorithm>

namespace weft {

namespace {

bool generates(const SpringClassSpec& springClass) {
    return springClass.enabled && springClass.stiffness > 0;
}

}  // namespace

double gridClothBytes(const GridSpec& grid, const ClothSpec& spec) {
    // In double: rows * cols of a refused grid may not fit any integer type worth using.
    const double r = std::max(grid.rows, 0), c = std::max(grid.cols, 0);
    const double particles = r * c;
    const double cells = std::max(r - 1, 0.0) * std::max(c - 1, 0.0);
    double springs = double(spec.springList.size());
    if (generates(spec.structural)) springs += r * std::max(c - 1, 0.0) + c * std::max(r - 1, 0.0);
    if (generates(spec.shear)) springs += 2 * cells;
    if (generates(spec.bend)) springs += r * std::max(c - 2, 0.0) + c * std::max(r - 2, 0.0);
    const double triangles = 2 * cells;

    // Cloth.h: x, v, force, restX (Vec3), uv (Vec2), mass, invMass (Real) per particle;
    // i, j (Index), restLength, stiffness, damping (Real), kind (1 byte) per spring.
    const double perParticle = 4 * sizeof(Vec3) + sizeof(Vec2) + 2 * sizeof(Real);
    const double perSpring = 2 * sizeof(Index) + 3 * sizeof(Real) + sizeof(SpringKind);
    const double perTriangle = 3 * sizeof(Index);
    const double cloth = particles * perParticle + springs * perSpring + triangles * perTriangle;
    // The running cloth and its initial copy, plus the masses' two per-particle doubles.
    return 2 * cloth + particles * 2 * sizeof(double);
}

double meshClothBytes(std::size_t vertices, std::size_t triangles, const ClothSpec& spec) {
    const double v = double(vertices), t = double(triangles);
    // At most three edges per triangle (each a structural spring), and at most one pair of
    // triangles, so one shear or bend spring, per edge shared by two.
    const double edges = 3 * t;
    double springs = double(spec.springList.size());
    if (generates(spec.structural)) springs += edges;
    if (generates(spec.shear) || generates(spec.bend)) springs += edges / 2;

    // The running cloth and its initial copy, as for a grid (Cloth.h), with a mesh's vertex
    // colours and its corners' own uvs (a texture seam).
    const double perParticle = 5 * sizeof(Vec3) + sizeof(Vec2) + 2 * sizeof(Real);
    const double perSpring = 2 * sizeof(Index) + 3 * sizeof(Real) + sizeof(SpringKind);
    const double perTriangle = 3 * sizeof(Index) + 3 * sizeof(Vec2);
    const double cloth = v * perParticle + springs * perSpring + t * perTriangle;
    // MeshSprings.cpp's temporaries: an edge record (two ends, a count, two opposite
    // vertices and their triangles) and a hash-map entry of about 48 bytes for each edge.
    const double perEdge =
        2 * sizeof(Index) + sizeof(int) + 2 * sizeof(Index) + 2 * sizeof(std::size_t) + 48;
    return 2 * cloth + v * 2 * sizeof(double) + edges * perEdge;
}

}  // namespace weft
