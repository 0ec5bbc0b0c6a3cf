#pragma once
// Registers a component type compiled into the test program itself (Registry::addBuiltin),
// for tests that need components made for them. `origin` names the test.

#include <weft/Registry.h>

#include <memory>
#include <string>

namespace weft::test {

template <class T>
void addBuiltinType(Registry& registry, const std::string& type, const std::string& origin) {
    ComponentInfo info;
    info.type = type;
    info.kind = T().kind();
    info.description = "A component of the " + origin + ".";
    info.create = [] { return std::unique_ptr<Component>(new T()); };
    registry.addBuiltin(std::move(info), origin);
}

}  // namespace weft::test
