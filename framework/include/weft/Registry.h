#pragma once
// The component registry: loads plugin files, keeps a status per file, and creates
// components by type name.
//
// Search order (Registry::searchPath): the --plugin-dir directories, then the entries of
// WEFT_PLUGIN_PATH (colon-separated), then the plugin directory beside libweft
// (<libdir>/weft/plugins, in the build tree and in an install). A library is never unloaded
// while a component created from it lives: every component holds its library.

#include <weft/PluginApi.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft {

enum class PluginStatus {
    Loaded,
    LoadError,         // dlopen failed; message holds its text
    NotAPlugin,        // no weft_plugin_entry symbol
    AbiMismatch,       // another kPluginAbiVersion
    BuildKeyMismatch,  // another Weft version, compiler or standard library
    DuplicateType,     // declares a type that an earlier plugin declared; nothing registered
    RegistrationError  // threw or declared an invalid type while registering
};

const char* pluginStatusName(PluginStatus status);  // "loaded", "not a plugin", ...

struct PluginFileInfo {
    std::filesystem::path file;
    PluginStatus status = PluginStatus::LoadError;
    std::string message;                     // empty when loaded
    std::string name, version, description;  // from the manifest, when it was read
    std::vector<std::string> types;          // types it registered
};

// What Registry::reloadFile() did. When the new build is refused, nothing of the registry
// changed: the types keep coming from the build loaded before.
struct PluginReloadResult {
    std::filesystem::path file;  // as the registry names it (its originOf() value)
    PluginStatus status = PluginStatus::LoadError;  // Loaded: the new build is in use
    std::string message;                    // why the new build was refused; empty when loaded
    std::vector<std::string> types;         // what the file provides now
    std::vector<std::string> removedTypes;  // provided by the build before, not by this one
    bool loaded() const { return status == PluginStatus::Loaded; }
};

// Thrown by create() for an unknown type; the message lists the valid names of that kind.
class UnknownTypeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Registry {
public:
    Registry();
    ~Registry();
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    // The directories searched, in order, for the given --plugin-dir values.
    static std::vector<std::filesystem::path> searchPath(
        const std::vector<std::filesystem::path>& pluginDirs = {});
    // The plugin directory beside libweft.
    static std::filesystem::path builtinPluginDirectory();

    // Loads every shared library (*.so) of each directory, in name order.
    void loadDirectories(const std::vector<std::filesystem::path>& directories);
    // Loads one file; returns its status record (also kept in files()).
    const PluginFileInfo& loadFile(const std::filesystem::path& file);
    // Loads the current build of a plugin file loaded before (a rebuild replaced it) and,
    // when it passes every check of loadFile() — a type it provided before may be declared
    // again — moves that file's types to it: create() then makes instances of the new build,
    // while components of the old one keep their library loaded until they are destroyed.
    // The build is opened from a private copy, since the loader hands back the library
    // already loaded from the same path. A file never seen before is simply loaded.
    PluginReloadResult reloadFile(const std::filesystem::path& file);
    // Registers a component type compiled into the caller (tests, embedding programs).
    void addBuiltin(ComponentInfo info, const std::string& origin = "built-in");

    const std::vector<PluginFileInfo>& files() const { return files_; }
    std::vector<const ComponentInfo*> components() const;  // sorted by kind, then type
    std::vector<const ComponentInfo*> components(ComponentKind kind) const;
    const ComponentInfo* find(const std::string& type) const;
    // Where a type came from: a plugin file path, or the builtin origin.
    std::string originOf(const std::string& type) const;

    // A new component of that type, with its defaults. Throws UnknownTypeError.
    std::shared_ptr<Component> create(const std::string& type) const;
    // Same, and checks the kind (a collider type where a force is expected throws).
    std::shared_ptr<Component> create(const std::string& type, ComponentKind expected) const;

private:
    struct Library;
    struct Entry;
    // Opens `openPath` (the plugin file itself, or a copy of it) and runs every check;
    // on success `library` and `infos` hold what to register. Changes nothing.
    PluginFileInfo stage(const std::filesystem::path& file, const std::filesystem::path& openPath,
                         const std::vector<std::string>& ownTypes,
                         std::shared_ptr<Library>& library,
                         std::vector<ComponentInfo>& infos) const;
    std::vector<PluginFileInfo> files_;
    std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace weft
