// The tutorial plugin: what docs/writing-plugins.md walks through. One registration function
// declares every component type of the plugin; WEFT_PLUGIN writes the entry point that the
// registry looks for, with the ABI version and the build key of this compilation.

#include "BoxCollider.h"
#include "Vortex.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<tutorial::Vortex>(
        "vortex", "Wind swirling about an axis: a Rankine, solid-body or constant vortex.");
    registrar.add<tutorial::BoxCollider>(
        "box", "A box that may move and turn: continuous contact with restitution and friction, or "
               "the report's stop.");
}

}  // namespace

WEFT_PLUGIN("tutorial", "1.0.0", "The plugin of the tutorial: a vortex force and a box collider",
            registerComponents)
