// The `pins` plugin: the seed's fixed points.

#include "Pins.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::pins::Pins>("pins", "Pinned vertices (mass 0) that can be released, edited "
                                            "and moved.");
}

}  // namespace

WEFT_PLUGIN("pins", "1.0.0", "The seed's pinned points: hold, release and move vertices",
            registerComponents)
