#include <weft/Registry.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <map>
#include <set>
#include <unistd.h>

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
    std::string origin;  // plugin file, or "built-in"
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

std::vector<std::filesystem::path> Registry::searchPath(
    const std::vector<std::filesystem::path>& pluginDirs) {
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
            if (item.path().extension() == ".so" && !item.is_directory())
                libraries.push_back(item.path());
        std::sort(libraries.begin(), libraries.end());
        for (const auto& library : libraries) loadFile(library);
    }
}

namespace {

std::filesystem::path canonicalPluginPath(const std::filesystem::path& file) {
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
    return error ? file : canonical;
}

// The loader's text names the file it opened; a private copy is named as the plugin file.
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    if (from.empty() || from == to) return text;
    std::size_t at = text.find(from);
    while (at != std::string::npos) {
        text.replace(at, from.size(), to);
        at = text.find(from, at + to.size());
    }
    return text;
}

// A copy of a plugin file under a name of its own in the temporary folder, removed when this
// goes away: once dlopen has mapped it, the library no longer needs its file.
class PrivateCopy {
public:
    explicit PrivateCopy(const std::filesystem::path& source) {
        const std::string suffix = "-" + source.filename().string();
        std::error_code error;
        const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
        if (error) {
            error_ = "no temporary folder for a copy: " + error.message();
            return;
        }
        std::string name = (folder / ("weft-reload-XXXXXX" + suffix)).string();
        const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
        if (fd < 0) {
            error_ = "cannot create a copy in " + folder.string() + ": " + std::strerror(errno);
            return;
        }
        close(fd);
        path_ = name;
        std::filesystem::copy_file(source, path_, std::filesystem::copy_options::overwrite_existing,
                                   error);
        if (error)
            error_ =
                "cannot copy " + source.string() + " to " + path_.string() + ": " + error.message();
    }
    ~PrivateCopy() {
        std::error_code ignored;
        if (!path_.empty()) std::filesystem::remove(path_, ignored);
    }
    PrivateCopy(const PrivateCopy&) = delete;
    PrivateCopy& operator=(const PrivateCopy&) = delete;

    const std::filesystem::path& path() const { return path_; }
    const std::string& error() const { return error_; }  // empty when the copy is there

private:
    std::filesystem::path path_;
    std::string error_;
};

}  // namespace

PluginFileInfo Registry::stage(const std::filesystem::path& file,
                               const std::filesystem::path& openPath,
                               const std::vector<std::string>& ownTypes,
                               std::shared_ptr<Library>& library,
                               std::vector<ComponentInfo>& infos) const {
    PluginFileInfo record;
    record.file = file;
    auto finish = [&record](PluginStatus status, std::string message) {
        record.status = status;
        record.message = std::move(message);
        return record;
    };

    dlerror();
    void* handle = dlopen(openPath.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* text = dlerror();
        return finish(PluginStatus::LoadError,
                      text ? replaceAll(text, openPath.string(), file.string()) : "dlopen failed");
    }
    auto opened = std::make_shared<Library>();
    opened->handle = handle;

    auto entry = reinterpret_cast<PluginEntryFunction>(dlsym(handle, kPluginEntrySymbol));
    if (!entry)
        return finish(PluginStatus::NotAPlugin,
                      std::string("no ") + kPluginEntrySymbol + " entry point: not a Weft plugin");
    const PluginManifest* manifest = entry();
    if (!manifest)
        return finish(PluginStatus::NotAPlugin,
                      std::string(kPluginEntrySymbol) + " returned no manifest");
    if (manifest->abiVersion != kPluginAbiVersion)
        return finish(PluginStatus::AbiMismatch,
                      "plugin ABI version " + std::to_string(manifest->abiVersion) +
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
        return finish(PluginStatus::RegistrationError,
                      std::string("registration threw: ") + e.what());
    } catch (...) {
        return finish(PluginStatus::RegistrationError, "registration threw an unknown exception");
    }
    std::set<std::string> seen;
    for (const ComponentInfo& info : staging.infos) {
        if (!isSnakeCase(info.type))
            return finish(PluginStatus::RegistrationError,
                          "type name '" + info.type + "' is not snake_case");
        if (!info.create)
            return finish(PluginStatus::RegistrationError,
                          "type '" + info.type + "' has no factory");
        if (!seen.insert(info.type).second)
            return finish(PluginStatus::DuplicateType, "declares type '" + info.type + "' twice");
        const bool own = std::find(ownTypes.begin(), ownTypes.end(), info.type) != ownTypes.end();
        if (!own && find(info.type))
            return finish(PluginStatus::DuplicateType,
                          "type '" + info.type + "' is already provided by " + originOf(info.type));
    }
    for (const ComponentInfo& info : staging.infos) record.types.push_back(info.type);
    infos = std::move(staging.infos);
    library = std::move(opened);
    return finish(PluginStatus::Loaded, "");
}

const PluginFileInfo& Registry::loadFile(const std::filesystem::path& file) {
    const std::filesystem::path canonical = canonicalPluginPath(file);
    for (const PluginFileInfo& known : files_)
        if (known.file == canonical) return known;

    std::shared_ptr<Library> library;
    std::vector<ComponentInfo> infos;
    PluginFileInfo record = stage(canonical, canonical, {}, library, infos);
    for (ComponentInfo& info : infos)
        entries_.push_back(std::make_unique<Entry>(Entry{library, std::move(info),
                                                         canonical.string()}));
    files_.push_back(std::move(record));
    return files_.back();
}

PluginReloadResult Registry::reloadFile(const std::filesystem::path& file) {
    PluginReloadResult result;
    result.file = canonicalPluginPath(file);
    auto known = std::find_if(files_.begin(), files_.end(),
                              [&](const PluginFileInfo& f) { return f.file == result.file; });
    if (known == files_.end()) {
        const PluginFileInfo& loaded = loadFile(result.file);
        result.status = loaded.status;
        result.message = loaded.message;
        result.types = loaded.types;
        return result;
    }

    // The types of a build that is running may be declared again; a build that was refused
    // registered nothing.
    const bool running = known->status == PluginStatus::Loaded;
    const std::vector<std::string> before = running ? known->types : std::vector<std::string>{};
    std::shared_ptr<Library> library;
    std::vector<ComponentInfo> infos;
    PluginFileInfo record;
    {
        const PrivateCopy copy(result.file);
        if (!copy.error().empty()) {
            result.message = copy.error();
            return result;
        }
        record = stage(result.file, copy.path(), before, library, infos);
    }
    result.status = record.status;
    result.message = record.message;
    if (record.status != PluginStatus::Loaded) {
        // Nothing of a refused build ran: its record now says why this one is refused too.
        if (!running) *known = std::move(record);
        result.types = known->types;
        return result;
    }

    const std::string origin = result.file.string();
    std::erase_if(entries_, [&](const std::unique_ptr<Entry>& e) {
        return e->library && e->origin == origin;
    });
    for (ComponentInfo& info : infos)
        entries_.push_back(std::make_unique<Entry>(Entry{library, std::move(info), origin}));
    for (const std::string& type : before)
        if (std::find(record.types.begin(), record.types.end(), type) == record.types.end())
            result.removedTypes.push_back(type);
    result.types = record.types;
    *known = std::move(record);
    return result;
}

void Registry::addBuiltin(ComponentInfo info, const std::string& origin) {
    if (!isSnakeCase(info.type))
        throw std::invalid_argument("type name '" + info.type + "' is not snake_case");
    if (find(info.type))
        throw std::invalid_argument("type '" + info.type + "' is already provided by " +
                                    originOf(info.type));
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
    if (!found)
        throw UnknownTypeError("unknown component type '" + type +
                               "'; known types: " + knownTypes(components()));
    std::unique_ptr<Component> made = found->info.create();
    if (!made) throw UnknownTypeError("the factory of '" + type + "' returned nothing");
    made->setType(type);
    // The deleter keeps the library loaded until the component is gone; it is defined here,
    // in libweft, so that no code of the plugin runs after the library may close.
    std::shared_ptr<Library> library = found->library;
    return std::shared_ptr<Component>(made.release(),
                                      [library](Component* component) { delete component; });
}

std::shared_ptr<Component> Registry::create(const std::string& type, ComponentKind expected) const {
    const std::string kind = componentKindName(expected);
    const ComponentInfo* info = find(type);
    if (!info || info->kind != expected) {
        std::string message =
            info ? "'" + type + "' is a " + componentKindName(info->kind) + ", not a " + kind
                 : "unknown " + kind + " type '" + type + "'";
        throw UnknownTypeError(message + "; valid " + kind +
                               " types: " + knownTypes(components(expected)));
    }
    return create(type);
}

}  // namespace weft
