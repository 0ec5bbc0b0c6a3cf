#pragma once
// The scene's events and tracks that name a component the scene no longer has, taken out of
// it and kept to be put back: a scene whose event or track names a missing component does not
// load again (`event ... names no component`), so removing a component, or replacing the
// integrator, takes them along, and the undo brings them back at their places.

#include <weft/Scene.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace weft::editor {

struct OrphanedReferences {
    std::vector<std::pair<std::size_t, SceneEvent>> events;  // each with its index
    std::vector<std::pair<std::size_t, SceneTrack>> tracks;

    // Takes out of the scene every event and track whose component it cannot find.
    static OrphanedReferences takeFrom(Scene& scene);
    // Puts them back where they were taken from (call in the reverse order of takeFrom).
    void restoreTo(Scene& scene) const;
};

}  // namespace weft::editor
