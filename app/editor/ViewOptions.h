#pragma once
// What the viewport shows, and how a drag ends. Read by the renderers on every paint, so a
// toggle takes effect at the next frame.

#include <weft/Types.h>

namespace weft::editor {

struct ViewOptions {
    bool wireframe = false;      // triangle edges drawn over the shaded cloth
    bool springs = false;        // every spring as a line
    bool particles = false;      // every particle as a point (pins are always marked)
    bool strainHeatMap = false;  // cloth and springs coloured by strain instead of colour/texture
    bool colliders = true;       // the surfaces of Drawable components: ground, solids
    bool overlays = true;        // what Overlay components draw: wind, vortex axes, pin paths
    // A dragged particle stays pinned where it was let go (undoable), instead of getting its
    // previous state back.
    bool keepPinnedAfterDrag = false;
    // The camera's target follows the cloth's centre at every frame.
    bool followCloth = false;

    // The strain (l - L0) / L0 shown at the hot end of the heat map; larger strains saturate.
    double strainRange = 0.1;

    // Linear RGB in [0, 1].
    Vec3 clothColor = Vec3(0.80f, 0.38f, 0.26f);  // where the scene has no texture
    Vec3 backgroundColor = Vec3(0.17f, 0.19f, 0.22f);
};

}  // namespace weft::editor
