#pragma once
// Where each part of the scene being built was written. The sections fill it as they read;
// the scene-level problems are placed from it, and the loaded scene keeps it as
// Scene::sourceLocations for the problems found after loading.

#include "SceneNodes.h"

#include <weft/Component.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace weft::detail {

struct ScenePlaces {
    Where root;
    Where integrator;
    bool integratorReported = false;  // its absence or failure is already diagnosed
    std::map<const Component*, Where> components;
    std::map<std::string, Where> cloth;  // "cloth", "cloth.mesh", ...
    std::map<const Component*, std::map<std::string, Where>> parameters;
    std::vector<Where> events;  // parallel to scene.events
    std::vector<Where> tracks;  // parallel to scene.tracks: where each `param` was written
    // Names of components that could not be created: events and tracks naming them are not reported
    // again as naming an unknown component.
    std::set<std::string> failedNames;
};

}  // namespace weft::detail
