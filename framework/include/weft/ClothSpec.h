#pragma once
// How a scene describes its cloth (the `cloth:` section): what is saved, and what the
// builders turn into a Cloth. The scene keeps the description, never the built arrays, so
// that saving writes what the author wrote and reset rebuilds the same cloth.

#include <weft/Types.h>

#include <optional>
#include <string>
#include <vector>

namespace weft {

struct GridSpec {
    enum class Plane { XY, XZ };
    int rows = 32;
    int cols = 32;
    double width = 2.0;   // m, along +x
    double height = 2.0;  // m, along -y (plane xy) or +z (plane xz)
    Vec3d origin = Vec3d(-1, 0, 0);
    Plane plane = Plane::XY;
};

// Vertex (row, col) of a grid has index row * cols + col.
inline Index gridIndex(const GridSpec& grid, int row, int col) { return row * grid.cols + col; }

struct SpringClassSpec {
    bool enabled = true;   // false: no springs of this class are generated
    double stiffness = 0;  // N/m
    double damping = 0;    // N s/m
};

// A spring given by the scene itself: `cloth.springs.list: [[i, j, stiffness, rest], ...]`,
// optionally with a fifth value, the damping.
struct AuthoredSpring {
    Index i = 0, j = 0;
    double stiffness = 0;
    double restLength = 0;
    double damping = 0;
};

struct MassSpec {
    enum class Mode {
        Total,      // `mass:` kg for the whole cloth, spread by lumped triangle area
        PerVertex,  // `vertex_mass:` kg each (one value for all, or one per vertex)
        Density     // `density:` kg/m², lumped by triangle area
    };
    Mode mode = Mode::Total;
    double value = 1.0;
    std::vector<double> perVertex;  // PerVertex with a list
};

struct ClothSpec {
    std::optional<GridSpec> grid;  // either a grid ...
    std::string mesh;              // ... or a mesh file, relative to the scene file
    MassSpec mass;
    SpringClassSpec structural{true, 1000, 0.5};
    SpringClassSpec shear{true, 500, 0.5};
    SpringClassSpec bend{true, 50, 0.1};
    std::vector<AuthoredSpring> springList;
    std::string texture;  // image for the editor, relative to the scene file
};

}  // namespace weft
