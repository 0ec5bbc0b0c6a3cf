#pragma once
// The plugin ABI. A plugin is a shared library exporting one C function,
//
//     extern "C" const weft::PluginManifest* weft_plugin_entry();
//
// whose manifest starts with the ABI version (read before anything else) and carries a
// build key (Weft version, compiler, standard library): components are C++ objects that
// cross the library boundary, so both must match libweft's exactly. WEFT_PLUGIN writes the
// entry point:
//
//     static void registerAll(weft::ComponentRegistrar& r) {
//         r.add<Gravity>("gravity", "Uniform gravitational acceleration.");
//     }
//     WEFT_PLUGIN("gravity", "1.0.0", "Gravity as the seed applies it", registerAll)

#include <weft/Component.h>
#include <weft/Export.h>
#include <weft/Version.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>

namespace weft {

// Bumped whenever a public class layout, a virtual function or the manifest changes.
inline constexpr std::uint32_t kPluginAbiVersion = 7;

using ComponentFactory = std::function<std::unique_ptr<Component>()>;

struct ComponentInfo {
    std::string type;  // snake_case, unique across all plugins
    ComponentKind kind = ComponentKind::Force;
    std::string description;  // one sentence
    ComponentFactory create;
};

class ComponentRegistrar {
public:
    virtual ~ComponentRegistrar();
    virtual void add(ComponentInfo info) = 0;

    template <class T>
    void add(std::string type, std::string description) {
        static_assert(std::is_base_of_v<Component, T>, "components derive from weft::Component");
        ComponentInfo info;
        info.type = std::move(type);
        info.kind = T().kind();
        info.description = std::move(description);
        info.create = [] { return std::unique_ptr<Component>(new T()); };
        add(std::move(info));
    }
};

struct PluginManifest {
    std::uint32_t abiVersion;  // first: a loader reads it before trusting anything else
    const char* buildKey;
    const char* name;
    const char* version;
    const char* description;
    void (*registerComponents)(ComponentRegistrar&);
};

using PluginEntryFunction = const PluginManifest* (*)();
inline constexpr const char* kPluginEntrySymbol = "weft_plugin_entry";

}  // namespace weft

// The build key of the translation unit that expands it (the plugin's own compiler).
#define WEFT_BUILD_KEY_STRING \
    "weft " WEFT_VERSION_STRING "; " WEFT_COMPILER_STRING "; " WEFT_STDLIB_STRING

#define WEFT_PLUGIN(pluginName, pluginVersion, pluginDescription, registerFunction) \
    extern "C" WEFT_PLUGIN_EXPORT const weft::PluginManifest* weft_plugin_entry() { \
        static const weft::PluginManifest manifest{                                 \
            weft::kPluginAbiVersion, WEFT_BUILD_KEY_STRING, pluginName,             \
            pluginVersion,           pluginDescription,     &(registerFunction)};   \
        return &manifest;                                                           \
    }
