#pragma once
// A scene for collider tests: particle 0 of 1 kg at `origin` (YAML, "[x, y, z]"), from a
// 2 x 2 grid without springs whose other three vertices are 100 m away, clear of the
// colliders; semi-implicit Euler without viscosity at `dt`, gravity or none, and the
// `colliders` given (YAML list items). `file` is where the scene says it came from: relative
// file parameters (a mesh collider's) resolve against its folder.
//
// The grid's two triangles join particle 0 to the far vertices by edges 100 m long, which
// pass near a solid the particle touches; a collider with sharp features (a mesh) keeps such
// edges off its own. A test of the particle alone drops them (dropTriangles).

#include "TestSupport.h"

#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <string>

namespace weft::test {

inline Scene particleScene(const std::string& origin, double dt, const std::string& colliders,
                           bool gravity, const std::string& file = "particle.yaml") {
    return parseScene("weft: 1\n"
                      "cloth:\n"
                      "  grid: {rows: 2, cols: 2, width: 100, height: 100, plane: xz, origin: " +
                          origin +
                          "}\n"
                          "  vertex_mass: 1\n"
                          "  springs: {structural: false, shear: false, bend: false}\n"
                          "integrator: {type: semi_implicit_euler, dt: " +
                          std::to_string(dt) + ", viscosity: 1}\n" +
                          (gravity ? "forces: [{type: gravity}]\n" : "") + "colliders:\n" +
                          colliders,
                      file, plugins());
}

// Particle 0 alone: the simulation's cloth without triangles, so without edges.
inline void dropTriangles(Simulation& simulation) { simulation.cloth().triangles.clear(); }

}  // namespace weft::test
