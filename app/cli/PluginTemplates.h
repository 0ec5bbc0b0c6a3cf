#pragma once
// What `weft new-plugin` writes: a CMake project that builds one plugin against an installed
// Weft (find_package(Weft) and weft_add_plugin), a minimal but working component of the
// chosen kind, its registration, and a QtTest test of it that passes.

#include <weft/Component.h>

#include <string>
#include <vector>

namespace weft::cli {

struct TemplateFile {
    std::string path;  // relative to the plugin's folder, '/'-separated
    std::string text;
};

// The files of a plugin called `name` (a lower-case C identifier, also its component type
// and its CMake target) whose one component is of the given kind.
std::vector<TemplateFile> pluginTemplate(const std::string& name, ComponentKind kind);

// "my_force" -> "MyForce": the class name of the component.
std::string className(const std::string& name);

}  // namespace weft::cli
