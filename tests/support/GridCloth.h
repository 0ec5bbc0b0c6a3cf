#pragma once
// A grid's cloth as the builder makes it, without a scene: its geometry and the springs of a
// default ClothSpec (structural, shear and bend), unit masses, nothing pinned. For the tests of
// the pieces that work on a cloth alone (xpbd's chains and tethers).

#include <weft/ClothBuilder.h>

namespace weft::test {

inline Cloth gridCloth(const GridSpec& grid) {
    ClothSpec spec;
    spec.grid = grid;
    Cloth cloth = buildGridGeometry(grid);
    addGridSprings(cloth, grid, spec);
    cloth.mass.assign(cloth.particleCount(), 1);
    cloth.invMass.assign(cloth.particleCount(), 1);
    return cloth;
}

}  // namespace weft::test
