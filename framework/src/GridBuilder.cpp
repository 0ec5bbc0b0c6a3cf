// The grid generator: a rows x cols sheet of particles, two triangles per quad, and the
// classic mass-spring pattern (structural along rows and columns, shear across each quad's
// diagonals, bend skipping one vertex).

#include <weft/ClothBuilder.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace weft {

namespace {

void validateGrid(const GridSpec& grid) {
    auto fail = [](const std::string& what) { throw BuildError("cloth", "cloth grid: " + what); };
    if (grid.rows < 2) fail("rows must be at least 2 (got " + std::to_string(grid.rows) + ")");
    if (grid.cols < 2) fail("cols must be at least 2 (got " + std::to_string(grid.cols) + ")");
    const std::int64_t count = std::int64_t(grid.rows) * std::int64_t(grid.cols);
    if (count > std::int64_t(std::numeric_limits<Index>::max()))
        fail("rows * cols = " + std::to_string(count) + " particles exceeds the index range");
    auto checkSize = [&](const char* name, double value) {
        if (!std::isfinite(value) || value <= 0) {
            std::ostringstream text;
            text << name << " must be a finite length > 0 m (got " << value << ")";
            fail(text.str());
        }
    };
    checkSize("width", grid.width);
    checkSize("height", grid.height);
    if (!grid.origin.allFinite()) fail("origin must be finite");
}

bool generates(const SpringClassSpec& springClass) {
    return springClass.enabled && springClass.stiffness > 0;
}

}  // namespace

Cloth buildGridGeometry(const GridSpec& grid) {
    validateGrid(grid);
    Cloth cloth;
    const std::size_t n = std::size_t(grid.rows) * std::size_t(grid.cols);
    cloth.resize(n);
    cloth.gridRows = grid.rows;
    cloth.gridCols = grid.cols;

    // Positions in double, rounded once to float, so the spacing stays uniform to float
    // precision however large the grid. Dividing (rather than adding up a step) puts the last
    // row and column exactly on the far edge.
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const double s = double(c) / double(grid.cols - 1);
            const double t = double(r) / double(grid.rows - 1);
            const Vec3d offset = grid.plane == GridSpec::Plane::XY
                                     ? Vec3d(s * grid.width, -t * grid.height, 0)
                                     : Vec3d(s * grid.width, 0, t * grid.height);
            const Index p = gridIndex(grid, r, c);
            cloth.x[p] = (grid.origin + offset).cast<Real>();
            cloth.uv[p] = Vec2(Real(s), Real(1.0 - t));
        }
    }
    cloth.restX = cloth.x;

    // (a, c, d) and (a, d, b) turn counter-clockwise seen from +z in plane xy (row r+1 lies
    // below row r), and their normal is +y in plane xz (row r+1 lies at larger z).
    cloth.triangles.v.reserve(std::size_t(grid.rows - 1) * std::size_t(grid.cols - 1) * 2);
    for (int r = 0; r + 1 < grid.rows; ++r) {
        for (int c = 0; c + 1 < grid.cols; ++c) {
            const Index a = gridIndex(grid, r, c), b = gridIndex(grid, r, c + 1);
            const Index cc = gridIndex(grid, r + 1, c), d = gridIndex(grid, r + 1, c + 1);
            cloth.triangles.add(a, cc, d);
            cloth.triangles.add(a, d, b);
        }
    }
    return cloth;
}

void addGridSprings(Cloth& cloth, const GridSpec& grid, const ClothSpec& spec) {
    validateGrid(grid);
    if (cloth.particleCount() != std::size_t(grid.rows) * std::size_t(grid.cols))
        throw BuildError("cloth", "cloth grid: the cloth has " +
                                      std::to_string(cloth.particleCount()) +
                                      " particles, the grid " + std::to_string(grid.rows) + " x " +
                                      std::to_string(grid.cols));
    const int rows = grid.rows, cols = grid.cols;
    auto add = [&](Index a, Index b, const SpringClassSpec& springClass, SpringKind kind) {
        cloth.springs.add(a, b, (cloth.x[b] - cloth.x[a]).norm(), Real(springClass.stiffness),
                          Real(springClass.damping), kind);
    };
    auto at = [&](int r, int c) { return gridIndex(grid, r, c); };
    const SpringKind structural = SpringKind::Structural;

    if (generates(spec.structural)) {
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                if (c + 1 < cols) add(at(r, c), at(r, c + 1), spec.structural, structural);
                if (r + 1 < rows) add(at(r, c), at(r + 1, c), spec.structural, structural);
            }
    }
    if (generates(spec.shear)) {
        for (int r = 0; r + 1 < rows; ++r)
            for (int c = 0; c + 1 < cols; ++c) {
                add(at(r, c), at(r + 1, c + 1), spec.shear, SpringKind::Shear);
                add(at(r, c + 1), at(r + 1, c), spec.shear, SpringKind::Shear);
            }
    }
    if (generates(spec.bend)) {
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                if (c + 2 < cols) add(at(r, c), at(r, c + 2), spec.bend, SpringKind::Bend);
                if (r + 2 < rows) add(at(r, c), at(r + 2, c), spec.bend, SpringKind::Bend);
            }
    }
}

}  // namespace weft
