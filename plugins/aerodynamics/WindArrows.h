#pragma once
// The air drawn over the scene: arrows of the air's velocity at the points of a lattice
// around the cloth, each along the velocity there and as long as its speed in a scale that
// stays fixed while the wind blows (the field's typical top speed fills 80 % of a lattice
// cell), so that gusts are seen to grow and fall; slow air is blue, fast air orange.

#include "WindField.h"

#include <weft/Overlay.h>

namespace weft::aerodynamics {

// Adds nothing for still air or a cloth without particles.
void addWindArrows(const WindField& field, double time, const Cloth& cloth, OverlayShapes& shapes);

}  // namespace weft::aerodynamics
