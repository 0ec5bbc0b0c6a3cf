#include <weft/PluginApi.h>

static void registerNothing(weft::ComponentRegistrar&) {}

// A plugin built against a future ABI: the loader must stop at the version field.
extern "C" WEFT_PLUGIN_EXPORT const weft::PluginManifest* weft_plugin_entry() {
    static const weft::PluginManifest manifest{weft::kPluginAbiVersion + 41, "weft 99.0.0", "fake_wrong_abi",
                                               "1.0.0", "Another ABI version", &registerNothing};
    return &manifest;
}
