#pragma once
// File > New: an empty scene with a default cloth — a 2 m square of 32 x 32 particles lying
// flat a metre above a ground, with its springs, gravity and XPBD at 60 Hz, and nothing else:
// no pins, no wind, no solids. It falls and lies on the ground.

namespace weft::editor {

// The scene's YAML text, in the scene format (docs/scene-format.md).
const char* defaultSceneYaml();

}  // namespace weft::editor
