#include "DefaultScene.h"

namespace weft::editor {

const char* defaultSceneYaml() {
    return R"(weft: 1
name: Untitled
description: A cloth falling onto the ground
cloth:
  grid: {rows: 32, cols: 32, width: 2.0, height: 2.0, origin: [-1, 1, -1], plane: xz}
  mass: 1.0
  springs:
    structural: {stiffness: 100000, damping: 0.5}
    shear: {stiffness: 500, damping: 0.5}
    bend: {stiffness: 50, damping: 0.1}
integrator: {type: xpbd, dt: 0.0166666666667, substeps: 10, damping_rate: 0.8}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
colliders:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], response: contact, mu: 0.5}
)";
}

}  // namespace weft::editor
