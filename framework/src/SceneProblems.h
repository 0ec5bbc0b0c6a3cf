#pragma once
// The problems of the scene as a whole, placed in its file.

#include "ScenePlaces.h"
#include "SceneReader.h"

#include <weft/Scene.h>

namespace weft::detail {

// Reports each of scene.problems() at the part of the file it concerns: the integrator key,
// the later of two components with one name, an event's `do`.
void reportSceneProblems(SceneReader& reader, const ScenePlaces& places, const Scene& scene);

}  // namespace weft::detail
