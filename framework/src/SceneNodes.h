#pragma once
// The YAML tree as the scene loader walks it: places in the file, the fields of a map in
// file order, and how a node reads in a message.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace weft::detail {

// 1-based place in the file; 0 when unknown.
struct Where {
    int line = 0;
    int column = 0;
};

Where whereOf(const YAML::Mark& mark);
Where whereOf(const YAML::Node& node);

// One `key: value` of a map. An empty value (`key:` and nothing) is a null node whose mark
// yaml-cpp puts at the next token, so problems with it are reported at the key.
struct Field {
    std::string key;
    YAML::Node keyNode;
    YAML::Node value;

    Where where() const { return value.IsNull() ? whereOf(keyNode) : whereOf(value); }
    Where keyWhere() const { return whereOf(keyNode); }
};

// The fields of a map, in file order.
struct Fields {
    std::vector<Field> list;

    const Field* find(const std::string& key) const {
        for (const Field& f : list)
            if (f.key == key) return &f;
        return nullptr;
    }
    // Index in file order, for "which of two came second".
    std::size_t position(const Field* f) const { return static_cast<std::size_t>(f - list.data()); }
};

// "a, b, c"
std::string joinNames(const std::vector<std::string>& names);

// "COMPONENT.NAME" (an event's `do`, a track's `param`) split at its first dot; nothing when
// either side is empty or there is no dot.
std::optional<std::pair<std::string, std::string>> splitComponentDot(const std::string& text);

// How a node looks, for "expected X, got Y".
std::string describe(const YAML::Node& node);

// A quoted scalar is a string by YAML's rules, never a number or a boolean.
bool isPlainScalar(const YAML::Node& node);

}  // namespace weft::detail
