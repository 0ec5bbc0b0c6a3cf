#include <weft/Registry.h>

#include <algorithm>
#include <cstdlib>
#include <dlfcn.h>
#include <map>
#include <set>

namespace weft {

const char* pluginStatusName(PluginStatus status) {
    switch (status) {
    case PluginStatus::Loaded: return "loaded";
    case PluginStatus::LoadError: return "load error";
    case PluginStatus::NotAPlugin: return "not a plugin";
    case PluginStatus::AbiMismatch: return "ABI mismatch";
    case PluginStatus::BuildKeyMismatch: return "build key mismatch";
    case PluginStatus::DuplicateType: return "duplicate type";
    case PluginStatus::RegistrationError: return "registration error";
    }
    return "unknown";
}

// A loaded shared library, closed when the last component made from it is gone.
struct Registry::Library {
    void* handle = nullptr;
    ~Library() {
        if (handle) dlclose(handle);
    }
};

struct Registry::Entry {
    // First, so that it is destroyed last: the factory in `info` is code of the library.
    std::shared_ptr<Library> library;  // null for built-in types
    ComponentInfo info;
    std::string origin;                // plugin file, or "built-in"
};

Registry::Registry() = default;
Registry::~Registry() = default;

namespace {

void anchor() {}

// Collects what a plugin registers, so that the whole plugin is accepted or refused.
class StagingRegistrar : public ComponentRegistrar {
public:
    using ComponentRegistrar::add;
    void add(ComponentInfo info) override { infos.push_back(std::move(info)); }
    std::vector<ComponentInfo> infos;
};

bool isSnakeCase(const std::string& name) {
    if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
}

std::string buildKey() { return WEFT_BUILD_KEY_STRING; }

}  // namespace

std::filesystem::path Registry::builtinPluginDirectory() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&anchor), &info) && info.dli_fname) {
        std::error_code error;
        auto library = std::filesystem::canonical(info.dli_fname, error);
        if (!error) return library.parent_path() / "weft" / "plugins";
    }
    return {};
}

std::vector<std::filesystem::path> Registry::searchPath(const std::vector<std::filesystem::path>& pluginDirs) {
    std::vector<std::filesystem::path> path = pluginDirs;
    if (const char* env = std::getenv("WEFT_PLUGIN_PATH")) {
        std::string list = env;
        std::size_t start = 0;
        while (start <= list.size()) {
            const std::size_t end = std::min(list.find(':', start), list.size());
            if (end > start) path.emplace_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    if (auto builtin = builtinPluginDirectory(); !builtin.empty()) path.push_back(builtin);
    return path;
}

void Registry::loadDirectories(const std::vector<std::filesystem::path>& directories) {
    for (const auto& directory : directories) {
        std::error_code error;
        if (!std::filesystem::is_directory(directory, error)) continue;
        std::vector<std::filesystem::path> libraries;
        for (const auto& item : std::filesystem::directory_iterator(directory, error))
            if (item.path().extension() == ".so" && !item.is_directory()) libraries.push_back(item.path());
        std::sort(libraries.begin(), libraries.end());
        for (const auto& library : libraries) loadFile(library);
    }
}

const PluginFileInfo& Registry::loadFile(const std::filesystem::path& file) {
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
    if (error) canonical = file;
    for (const PluginFileInfo& known : files_)
        if (known.file == canonical) return known;

    PluginFileInfo record;
    record.file = canonical;
    auto finish = [this, &record](PluginStatus status, std::string message) -> const PluginFileInfo& {
        record.status = status;
        record.message = std::move(message);
        files_.push_back(std::move(record));
        return files_.back();
    };

    dlerror();
    void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* text = dlerror();
        return finish(PluginStatus::LoadError, text ? text : "dlopen failed");
    }
    auto library = std::make_shared<Library>();
    library->handle = handle;

    auto entry = reinterpret_cast<PluginEntryFunction>(dlsym(handle, kPluginEntrySymbol));
    if (!entry)
        return finish(PluginStatus::NotAPlugin,
                      std::string("no ") + kPluginEntrySymbol + " entry point: not a Weft plugin");
    const PluginManifest* manifest = entry();
    if (!manifest) return finish(PluginStatus::NotAPlugin, std::string(kPluginEntrySymbol) + " returned no manifest");
    if (manifest->abiVersion != kPluginAbiVersion)
        return finish(PluginStatus::AbiMismatch, "plugin ABI version " + std::to_string(manifest->abiVersion) +
                                                     ", this Weft expects " + std::to_string(kPluginAbiVersion));
    record.name = manifest->name ? manifest->name : "";
    record.version = manifest->version ? manifest->version : "";
    record.description = manifest->description ? manifest->description : "";
    const std::string pluginKey = manifest->buildKey ? manifest->buildKey : "";
    if (pluginKey != buildKey())
        return finish(PluginStatus::BuildKeyMismatch,
                      "built as '" + pluginKey + "', this Weft is '" + buildKey() + "'");
    if (!manifest->registerComponents)
        return finish(PluginStatus::NotAPlugin, "the manifest has no registration function");

    StagingRegistrar staging;
    try {
        manifest->registerComponents(staging);
    } catch (const std::exception& e) {
        return finish(PluginStatus::RegistrationError, std::string("registration threw: ") + e.what());
    } catch (...) {
        return finish(PluginStatus::RegistrationError, "registration threw an unknown exception");
    }
    std::set<std::string> seen;
    for (const ComponentInfo& info : staging.infos) {
        if (!isSnakeCase(info.type))
            return finish(PluginStatus::RegistrationError,
                          "type name '" + info.type + "' is not snake_case");
        if (!info.create)
            return finish(PluginStatus::RegistrationError, "type '" + info.type + "' has no factory");
        if (!seen.insert(info.type).second)
            return finish(PluginStatus::DuplicateType, "declares type '" + info.type + "' twice");
        if (find(info.type))
            return finish(PluginStatus::DuplicateType,
                          "type '" + info.type + "' is already provided by " + originOf(info.type));
    }
    for (ComponentInfo& info : staging.infos) {
        record.types.push_back(info.type);
        entries_.push_back(std::make_unique<Entry>(Entry{library, std::move(info), canonical.string()}));
    }
    return finish(PluginStatus::Loaded, "");
}

void Registry::addBuiltin(ComponentInfo info, const std::string& origin) {
    if (!isSnakeCase(info.type)) throw std::invalid_argument("type name '" + info.type + "' is not snake_case");
    if (find(info.type))
        throw std::invalid_argument("type '" + info.type + "' is already provided by " + originOf(info.type));
    entries_.push_back(std::make_unique<Entry>(Entry{nullptr, std::move(info), origin}));
}

std::vector<const ComponentInfo*> Registry::components() const {
    std::vector<const ComponentInfo*> result;
    for (const auto& entry : entries_) result.push_back(&entry->info);
    std::sort(result.begin(), result.end(), [](const ComponentInfo* a, const ComponentInfo* b) {
        if (a->kind != b->kind) return a->kind < b->kind;
        return a->type < b->type;
    });
    return result;
}

std::vector<const ComponentInfo*> Registry::components(ComponentKind kind) const {
    std::vector<const ComponentInfo*> result;
    for (const ComponentInfo* info : components())
        if (info->kind == kind) result.push_back(info);
    return result;
}

const ComponentInfo* Registry::find(const std::string& type) const {
    for (const auto& entry : entries_)
        if (entry->info.type == type) return &entry->info;
    return nullptr;
}

std::string Registry::originOf(const std::string& type) const {
    for (const auto& entry : entries_)
        if (entry->info.type == type) return entry->origin;
    return {};
}

namespace {
std::string knownTypes(const std::vector<const ComponentInfo*>& infos) {
    if (infos.empty()) return "none are loaded";
    std::string text;
    for (std::size_t k = 0; k < infos.size(); ++k) text += (k ? ", " : "") + infos[k]->type;
    return text;
}
}  // namespace

std::shared_ptr<Component> Registry::create(const std::string& type) const {
    const Entry* found = nullptr;
    for (const auto& entry : entries_)
        if (entry->info.type == type) found = entry.get();
    if (!found) throw UnknownTypeError("unknown component type '" + type + "'; known types: " + knownTypes(components()));
    std::unique_ptr<Component> made = found->info.create();
    if (!made) throw UnknownTypeError("the factory of '" + type + "' returned nothing");
    made->setType(type);
    // The deleter keeps the library loaded until the component is gone; it is defined here,
    // in libweft, so that no code of the plugin runs after the library may close.
    std::shared_ptr<Library> library = found->library;
    return std::shared_ptr<Component>(made.release(), [library](Component* component) { delete component; });
}

std::shared_ptr<Component> Registry::create(const std::string& type, ComponentKind expected) const {
    const std::string kind = componentKindName(expected);
    const ComponentInfo* info = find(type);
    if (!info || info->kind != expected) {
        std::string message = info ? "'" + type + "' is a " + componentKindName(info->kind) + ", not a " + kind
                                   : "unknown " + kind + " type '" + type + "'";
        throw UnknownTypeError(message + "; valid " + kind + " types: " + knownTypes(components(expected)));
    }
    return create(type);
}

}  // namespace weft
