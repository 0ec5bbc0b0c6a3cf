// The `tearing` plugin: springs that break past a stretch ratio.

#include "Tearing.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::tearing::Tearing>("tearing",
                                          "Removes springs stretched past a ratio of their rest "
                                          "length, and the triangles along them.");
}

}  // namespace

WEFT_PLUGIN("tearing", "1.0.0", "The seed's tearing: over-stretched springs break",
            registerComponents)
