#pragma once
// The benchmark's standard scene, drape-N: an N x N grid, 2 m x 2 m, lying in the xz plane
// with vertex 0 at the origin, 1 kg in all, pinned at its corners 0 and N - 1 and released at
// rest. A preset (scenes/bench/drape_<integrator>.yaml) supplies everything else: the
// integrator and its settings, the forces, the spring constants.

#include <weft/Scene.h>

#include <string>

namespace weft::cli {

// "drape-64"
std::string drapeSceneName(int n);

// "swing-64"
std::string swingSceneName(int n);

// Turns a loaded preset into drape-N: replaces its cloth geometry and mass by drape-N's and
// points its one `pins` constraint at vertices 0 and N - 1. Throws std::invalid_argument
// naming what the preset lacks (no component with the pinning role, or more than one).
void makeDrape(Scene& preset, int n);

}  // namespace weft::cli

namespace weft::cli {

// Turns a loaded preset into swing-N: drape-N with no damping anywhere, so that what the
// integrator loses of the fall is its own doing. The cloth's springs get damping 0, and every
// component's parameters that damp: `damping_rate` 0, `viscosity` 1 (the seed's factor that
// keeps all of the velocity) and `damping_scale` 0. Call on a preset makeDrape would take.
void makeSwing(Scene& preset, int n);

}  // namespace weft::cli
