// Scene::problems() is the one judge of a sound scene, for the loader as for a scene built or
// edited in code; each problem says what it concerns, and the loader knows where that was
// written.

#include "SceneProblems.h"

namespace weft::detail {

void reportSceneProblems(SceneReader& reader, const ScenePlaces& places, const Scene& scene) {
    auto at = [&](const Component* c) {
        const auto it = places.components.find(c);
        return it == places.components.end() ? places.root : it->second;
    };
    for (const SceneProblem& problem : scene.problems()) {
        switch (problem.kind) {
        case SceneProblem::Kind::NoIntegrator:
            // Said already when the key is missing or its component could not be made.
            if (!places.integratorReported) reader.error(places.integrator, problem.message);
            break;
        case SceneProblem::Kind::DuplicateName:
            reader.error(at(problem.component), problem.message);
            break;
        case SceneProblem::Kind::UnknownTarget:
            // An event naming a component that could not be made says nothing new.
            if (places.failedNames.count(scene.events[*problem.event].component)) break;
            [[fallthrough]];
        case SceneProblem::Kind::UnknownAction:
            reader.error(places.events[*problem.event], problem.message);
            break;
        case SceneProblem::Kind::BadTrack:
            if (places.failedNames.count(scene.tracks[*problem.track].component)) break;
            reader.error(places.tracks[*problem.track], problem.message);
            break;
        }
    }
}

}  // namespace weft::detail
