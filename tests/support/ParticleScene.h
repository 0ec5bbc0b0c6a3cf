#pragma once
// A scene for collider tests: particle 0 of 1 kg at `origin` (YAML, "[x, y, z]"), from a
// 2 x 2 grid without springs whose other three vertices are 100 m away, clear of the
// colliders; semi-implicit Euler without viscosity at `dt`, gravity or none, and the
// `colliders` given (YAML list items). `file` is where the scene says it came from: relative
// file parameters (a mesh collider's) resolve against its folder.

#include "TestSupport.h"

#include <weft/SceneIO.h>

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

}  // namespace weft::test
