#include <weft/PluginApi.h>

static void registerNothing(weft::ComponentRegistrar&) {}

// The right ABI version, but built (it says) by another compiler.
extern "C" WEFT_PLUGIN_EXPORT const weft::PluginManifest* weft_plugin_entry() {
    static const weft::PluginManifest manifest{weft::kPluginAbiVersion,
                                               "weft 0.0.1; othercc 1.0; otherlib",
                                               "fake_wrong_build_key",
                                               "1.0.0",
                                               "Another build key",
                                               &registerNothing};
    return &manifest;
}
