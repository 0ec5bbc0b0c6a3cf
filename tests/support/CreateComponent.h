#pragma once
// A new component of a registry's type, as the base class the test drives it through
// (Force, Collider, ...). A type of another kind stops the test program with qFatal: the
// helper returns a value, so it cannot QVERIFY, and every check after it would fail for that
// one reason anyway.

#include "TestSupport.h"

#include <weft/Registry.h>

#include <QtGlobal>
#include <memory>
#include <string>

namespace weft::test {

template <class T>
std::shared_ptr<T> create(const Registry& registry, const std::string& type) {
    auto component = std::dynamic_pointer_cast<T>(registry.create(type));
    if (!component) qFatal("plugin type '%s' did not give the expected kind", type.c_str());
    return component;
}

// From the standard registry the whole test program shares (plugins()).
template <class T>
std::shared_ptr<T> create(const std::string& type) {
    return create<T>(plugins(), type);
}

}  // namespace weft::test
