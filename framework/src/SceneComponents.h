#pragma once
// The components of a scene file: `integrator:` and the lists `forces:`, `colliders:` and
// `constraints:`.

#include "ScenePlaces.h"
#include "SceneReader.h"

#include <weft/Registry.h>

#include <memory>
#include <string>
#include <vector>

namespace weft::detail {

// One component map ({type: ..., name: ..., enabled: ..., parameters}) made by the registry
// as a `kind`; null, with the problem reported, when it cannot be made. `what` names it in
// messages ("forces[2]"). Records where it and each of its parameters were written, or its
// name in places.failedNames when it could not be made.
std::shared_ptr<Component> readComponent(SceneReader& reader, ScenePlaces& places,
                                         const Registry& registry, const YAML::Node& node,
                                         Where where, ComponentKind kind, const std::string& what);

// The list of `kind` under its key of the scene (`forces:` ...) into `target`, each item
// read by readComponent. Defined for Force, Collider and Constraint.
template <class T>
void readComponentList(SceneReader& reader, ScenePlaces& places, const Registry& registry,
                       const Fields& root, ComponentKind kind,
                       std::vector<std::shared_ptr<T>>& target);

}  // namespace weft::detail
