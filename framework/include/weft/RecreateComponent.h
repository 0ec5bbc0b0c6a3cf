#pragma once
// Carrying a component over to another build of its plugin (live reload): a new instance of
// the same type from the registry, with the old instance's name, enabled state and parameter
// values. What the new build no longer accepts is listed, never fatal: a parameter that is
// gone, changed its type or refuses the old value keeps the new build's default.
//
// Only parameters cross over. State a component keeps beside them (a pin motion under way,
// a cache) starts afresh, as it does when the component is attached to a rebuilt cloth.

#include <weft/Component.h>

#include <memory>
#include <string>
#include <vector>

namespace weft {

class Registry;

struct RecreatedComponent {
    std::shared_ptr<Component> component;  // not attached yet
    // One sentence per parameter that did not carry over as it was, or that the new build
    // added: "wind.gust: no longer a parameter of wind; the value 2 is dropped".
    std::vector<std::string> notes;
};

// Throws UnknownTypeError when the registry no longer provides the type (or not as the same
// kind).
RecreatedComponent recreateComponent(const Registry& registry, const Component& old);

}  // namespace weft
