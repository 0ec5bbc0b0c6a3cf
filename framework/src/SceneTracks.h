#pragma once
// The `tracks:` section of a scene file.

#include "SceneReader.h"

#include <weft/Scene.h>

#include <vector>

namespace weft::detail {

// Appends each track of `f` (the `tracks:` field) that reads whole to scene.tracks, and where
// its `param` was written to `places`, in step. The scene's components must be read first:
// the keys' values are checked against the parameter's own spec when it exists (that it
// exists is the scene's judgement, Scene::problems).
void readTracks(SceneReader& reader, const Field& f, Scene& scene, std::vector<Where>& places);

}  // namespace weft::detail
