#include <weft/PluginApi.h>

static void registerNothing(weft::ComponentRegistrar&) {}

// A plugin built against a future ABI, one that this Weft will never have (the tests name
// its number): the loader must stop at the version field.
constexpr std::uint32_t kFutureAbiVersion = 43;
static_assert(kFutureAbiVersion != weft::kPluginAbiVersion);

extern "C" WEFT_PLUGIN_EXPORT const weft::PluginManifest* weft_plugin_entry() {
    static const weft::PluginManifest manifest{kFutureAbiVersion,     "weft 99.0.0",
                                               "fake_wrong_abi",      "1.0.0",
                                               "Another ABI version", &registerNothing};
    return &manifest;
}
