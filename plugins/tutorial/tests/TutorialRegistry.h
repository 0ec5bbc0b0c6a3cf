#pragma once
// The registry the tutorial's tests work with: the plugin this build made, loaded from its
// file as `weft` would load it, and the standard plugins of the Weft the test links (the
// folder beside libweft) for gravity, springs and an integrator. A test sees the components
// only through the framework's interfaces and their parameters, as the editor does.

#include <weft/Registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QtTest>
#include <memory>
#include <string>

namespace tutorial::test {

// A path given relative to the test program (TUTORIAL_PLUGIN_FILE, TUTORIAL_SOURCE_DIR).
inline std::string besideTest(const char* relative) {
    return QDir::cleanPath(QDir(QCoreApplication::applicationDirPath()).filePath(relative))
        .toStdString();
}

inline std::unique_ptr<weft::Registry> loadRegistry() {
    auto registry = std::make_unique<weft::Registry>();
    const std::string file = besideTest(TUTORIAL_PLUGIN_FILE);
    const weft::PluginFileInfo& own = registry->loadFile(file);
    if (own.status != weft::PluginStatus::Loaded)
        qFatal("%s: %s: %s", file.c_str(), weft::pluginStatusName(own.status), own.message.c_str());
    // Inside the Weft tree the tutorial sits in that folder too: loading a file twice is a
    // no-op, so it is not reported as a duplicate.
    registry->loadDirectories({weft::Registry::builtinPluginDirectory()});
    return registry;
}

// One registry for a whole test program.
inline weft::Registry& registry() {
    static const std::unique_ptr<weft::Registry> shared = loadRegistry();
    return *shared;
}

// A new component of that type and kind, as the base class T.
template <class T>
std::shared_ptr<T> create(const std::string& type, weft::ComponentKind kind) {
    auto component = std::dynamic_pointer_cast<T>(registry().create(type, kind));
    if (!component) qFatal("'%s' did not give the expected kind", type.c_str());
    return component;
}

}  // namespace tutorial::test
