#pragma once
// The `events:` section of a scene file.

#include "SceneReader.h"

#include <weft/Scene.h>

#include <vector>

namespace weft::detail {

// Appends each event of `f` (the `events:` field) that reads whole to scene.events, and
// where its `do` was written to `places`, in step. The scene's components must be read first.
void readEvents(SceneReader& reader, const Field& f, Scene& scene, std::vector<Where>& places);

}  // namespace weft::detail
