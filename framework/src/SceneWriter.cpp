// Writing YAML scenes: what the loader reads, laid out like a scene an author writes by hand.
// The text is built here rather than by YAML::Emitter so that numbers are written in their
// shortest exact form and the layout (flow style for small maps) is ours to choose; the same
// scene always gives the same text.

#include <weft/AtomicFile.h>
#include <weft/NumberText.h>
#include <weft/SceneIO.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace weft {

namespace {

constexpr std::size_t kLineLimit = 100;

// A real on its own keeps a decimal point (`mass: 1.0`), so a reader sees it is not a count.
std::string realText(double value) {
    std::string text = shortestNumberText(value);
    if (text.find_first_not_of("-0123456789") == std::string::npos) text += ".0";
    return text;
}

bool looksLikeNumber(const std::string& text) {
    if (text.find_first_of("0123456789") == std::string::npos) {
        std::string t;
        for (char c : text) t += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
        return t == ".inf" || t == "-.inf" || t == "+.inf" || t == ".nan";
    }
    return text.find_first_not_of("0123456789+-.e") == std::string::npos ||
           text.find_first_not_of("0123456789+-.E") == std::string::npos;
}

// A string as a YAML scalar: plain when no YAML reader could take it for anything else,
// double-quoted otherwise.
std::string stringText(const std::string& text) {
    static const std::string reserved[] = {"null", "Null",  "NULL",  "true",  "True",
                                           "TRUE", "false", "False", "FALSE", "yes",
                                           "Yes",  "YES",   "no",    "No",    "NO",
                                           "on",   "On",    "ON",    "off",   "Off",
                                           "OFF",  "y",     "Y",     "n",     "N"};
    auto plainChar = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '.' || c == '/' || c == '-' || c == '+' || c == ' ';
    };
    bool plain = !text.empty() && text.front() != ' ' && text.back() != ' ' &&
                 text.front() != '-' && text.front() != '+' && !looksLikeNumber(text);
    for (char c : text) plain = plain && plainChar(c);
    for (const std::string& word : reserved) plain = plain && text != word;
    if (plain) return text;

    std::string quoted = "\"";
    for (char c : text) {
        switch (c) {
        case '"': quoted += "\\\""; break;
        case '\\': quoted += "\\\\"; break;
        case '\n': quoted += "\\n"; break;
        case '\t': quoted += "\\t"; break;
        case '\r': quoted += "\\r"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                char escape[8];
                std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(c));
                quoted += escape;
            } else {
                quoted += c;
            }
        }
    }
    return quoted + "\"";
}

// A value to write: a scalar's text, a map or a sequence. `block` keeps a collection in
// block style even when it would fit on one line (the scene's main sections).
struct Out {
    // Defined after the class: Clang checks std::pair<std::string, Out> when it meets an
    // implicit constructor, and Out is incomplete until the closing brace.
    Out();
    enum class Kind { Scalar, Map, Sequence } kind = Kind::Scalar;
    std::string scalar;
    std::vector<std::pair<std::string, Out>> map;
    std::vector<Out> sequence;
    bool block = false;

    static Out text(std::string s) {
        Out o;
        o.scalar = std::move(s);
        return o;
    }
    static Out newMap(bool block = false) {
        Out o;
        o.kind = Kind::Map;
        o.block = block;
        return o;
    }
    static Out newSequence(bool block = false) {
        Out o;
        o.kind = Kind::Sequence;
        o.block = block;
        return o;
    }
    Out& add(std::string key, Out value) {
        map.emplace_back(std::move(key), std::move(value));
        return *this;
    }
    Out& add(std::string key, std::string value) {
        return add(std::move(key), text(std::move(value)));
    }
    Out& push(Out value) {
        sequence.push_back(std::move(value));
        return *this;
    }
    bool allScalars() const {
        for (const Out& item : sequence)
            if (item.kind != Kind::Scalar) return false;
        return true;
    }
};

Out::Out() = default;

Out vectorOut(const Vec3d& v) {
    Out o = Out::newSequence();
    for (int c = 0; c < 3; ++c) o.push(Out::text(shortestNumberText(v[c])));
    return o;
}

Out intListOut(const IntList& list) {
    Out o = Out::newSequence();
    for (std::int64_t n : list) o.push(Out::text(std::to_string(n)));
    return o;
}

Out valueOut(const ParamValue& value) {
    struct Visitor {
        Out operator()(bool b) const { return Out::text(b ? "true" : "false"); }
        Out operator()(std::int64_t i) const { return Out::text(std::to_string(i)); }
        Out operator()(double d) const { return Out::text(realText(d)); }
        Out operator()(const Vec3d& v) const { return vectorOut(v); }
        Out operator()(const std::string& s) const { return Out::text(stringText(s)); }
        Out operator()(const IntList& list) const { return intListOut(list); }
    };
    return std::visit(Visitor{}, value);
}

std::string flow(const Out& o) {
    switch (o.kind) {
    case Out::Kind::Scalar: return o.scalar;
    case Out::Kind::Map: {
        std::string text = "{";
        for (std::size_t k = 0; k < o.map.size(); ++k)
            text += (k ? ", " : "") + o.map[k].first + ": " + flow(o.map[k].second);
        return text + "}";
    }
    case Out::Kind::Sequence: {
        std::string text = "[";
        for (std::size_t k = 0; k < o.sequence.size(); ++k)
            text += (k ? ", " : "") + flow(o.sequence[k]);
        return text + "]";
    }
    }
    return {};
}

// A flow sequence of scalars that starts at `column` and breaks its lines before the limit;
// continuation lines start at `indent`, deeper than the key that owns the sequence.
std::string wrappedSequence(const Out& o, std::size_t column, std::size_t indent) {
    std::string text = "[";
    std::size_t at = column + 1;
    bool lineStart = true;
    for (std::size_t k = 0; k < o.sequence.size(); ++k) {
        const std::string piece = o.sequence[k].scalar + (k + 1 == o.sequence.size() ? "]" : ",");
        if (!lineStart && at + 1 + piece.size() > kLineLimit) {
            text += "\n" + std::string(indent, ' ');
            at = indent;
            lineStart = true;
        }
        if (!lineStart) {
            text += ' ';
            ++at;
        }
        text += piece;
        at += piece.size();
        lineStart = false;
    }
    return o.sequence.empty() ? "[]" : text;
}

void writeItem(std::string& out, std::size_t indent, const Out& item);

// `key: value` at `indent`, the value in flow style when it fits on the line.
void writeEntry(std::string& out, std::size_t indent, const std::string& key, const Out& value) {
    const std::string prefix = std::string(indent, ' ') + key + ":";
    if (value.kind == Out::Kind::Scalar) {
        out += prefix + " " + value.scalar + "\n";
        return;
    }
    const bool empty = value.kind == Out::Kind::Map ? value.map.empty() : value.sequence.empty();
    const std::string oneLine = flow(value);
    if (empty || (!value.block && prefix.size() + 1 + oneLine.size() <= kLineLimit)) {
        out += prefix + " " + oneLine + "\n";
    } else if (value.kind == Out::Kind::Map) {
        out += prefix + "\n";
        for (const auto& [k, v] : value.map) writeEntry(out, indent + 2, k, v);
    } else if (!value.block && value.allScalars()) {
        out += prefix + " " + wrappedSequence(value, prefix.size() + 1, indent + 2) + "\n";
    } else {
        out += prefix + "\n";
        for (const Out& item : value.sequence) writeItem(out, indent + 2, item);
    }
}

// `- item` with the dash at `indent`.
void writeItem(std::string& out, std::size_t indent, const Out& item) {
    const std::string dash = std::string(indent, ' ') + "- ";
    if (item.kind == Out::Kind::Scalar) {
        out += dash + item.scalar + "\n";
        return;
    }
    const bool empty = item.kind == Out::Kind::Map ? item.map.empty() : item.sequence.empty();
    const std::string oneLine = flow(item);
    if (empty || (!item.block && dash.size() + oneLine.size() <= kLineLimit)) {
        out += dash + oneLine + "\n";
    } else if (item.kind == Out::Kind::Map) {
        // The first entry shares the dash's line; the others align with it.
        std::string entries;
        for (const auto& [k, v] : item.map) writeEntry(entries, indent + 2, k, v);
        out += dash + entries.substr(indent + 2);
    } else if (item.allScalars()) {
        out += dash + wrappedSequence(item, dash.size(), indent + 2) + "\n";
    } else {
        out += std::string(indent, ' ') + "-\n";
        for (const Out& inner : item.sequence) writeItem(out, indent + 2, inner);
    }
}

Out springClassOut(const SpringClassSpec& spec) {
    if (!spec.enabled) return Out::text("false");
    Out o = Out::newMap();
    o.add("stiffness", realText(spec.stiffness)).add("damping", realText(spec.damping));
    return o;
}

Out clothOut(const ClothSpec& cloth) {
    Out o = Out::newMap(true);
    if (cloth.grid) {
        const GridSpec& g = *cloth.grid;
        Out grid = Out::newMap();
        grid.add("rows", std::to_string(g.rows))
            .add("cols", std::to_string(g.cols))
            .add("width", realText(g.width))
            .add("height", realText(g.height))
            .add("origin", vectorOut(g.origin))
            .add("plane", g.plane == GridSpec::Plane::XY ? "xy" : "xz");
        o.add("grid", std::move(grid));
    }
    if (!cloth.mesh.empty()) o.add("mesh", stringText(cloth.mesh));

    switch (cloth.mass.mode) {
    case MassSpec::Mode::Total: o.add("mass", realText(cloth.mass.value)); break;
    case MassSpec::Mode::Density: o.add("density", realText(cloth.mass.value)); break;
    case MassSpec::Mode::PerVertex:
        if (cloth.mass.perVertex.empty()) {
            o.add("vertex_mass", realText(cloth.mass.value));
        } else {
            Out list = Out::newSequence();
            for (double m : cloth.mass.perVertex) list.push(Out::text(shortestNumberText(m)));
            o.add("vertex_mass", std::move(list));
        }
        break;
    }

    // Every class is written, so the file says which ones the cloth has without relying on
    // the defaults (which depend on whether a list is given).
    Out springs = Out::newMap(true);
    springs.add("structural", springClassOut(cloth.structural))
        .add("shear", springClassOut(cloth.shear))
        .add("bend", springClassOut(cloth.bend));
    if (!cloth.springList.empty()) {
        Out list = Out::newSequence(true);
        for (const AuthoredSpring& s : cloth.springList) {
            Out spring = Out::newSequence();
            spring.push(Out::text(std::to_string(s.i)))
                .push(Out::text(std::to_string(s.j)))
                .push(Out::text(shortestNumberText(s.stiffness)))
                .push(Out::text(shortestNumberText(s.restLength)));
            if (s.damping != 0) spring.push(Out::text(shortestNumberText(s.damping)));
            list.push(std::move(spring));
        }
        springs.add("list", std::move(list));
    }
    o.add("springs", std::move(springs));
    if (!cloth.texture.empty()) o.add("texture", stringText(cloth.texture));
    return o;
}

Out componentOut(const Component& component) {
    Out o = Out::newMap();
    o.add("type", stringText(component.type()));
    if (component.hasExplicitName()) o.add("name", stringText(component.name()));
    if (!component.enabled()) o.add("enabled", "false");
    for (const Parameter& p : component.params().all()) o.add(p.spec.name, valueOut(p.get()));
    return o;
}

template <class T>
Out componentListOut(const std::vector<std::shared_ptr<T>>& components) {
    Out o = Out::newSequence(true);
    for (const auto& c : components) o.push(componentOut(*c));
    return o;
}

Out eventOut(const SceneEvent& event) {
    Out o = Out::newMap();
    o.add("at", realText(event.at)).add("do", stringText(event.component + "." + event.action));
    if (!event.args.empty()) {
        Out args = Out::newMap();
        for (const auto& [name, value] : event.args) args.add(name, valueOut(value));
        o.add("args", std::move(args));
    }
    return o;
}

Out trackOut(const SceneTrack& track) {
    Out keys = Out::newSequence(true);
    for (const SceneTrack::Key& key : track.keys) {
        Out pair = Out::newSequence();
        pair.push(Out::text(realText(key.time))).push(valueOut(key.value));
        keys.push(std::move(pair));
    }
    Out o = Out::newMap();
    o.add("param", stringText(track.component + "." + track.parameter))
        .add("keys", std::move(keys));
    return o;
}

}  // namespace

std::string sceneToYaml(const Scene& scene) {
    Out root = Out::newMap(true);
    root.add("weft", std::to_string(kSceneFormatVersion));
    root.add("name", stringText(scene.name));
    if (!scene.description.empty()) root.add("description", stringText(scene.description));
    root.add("cloth", clothOut(scene.cloth));
    if (scene.integrator) root.add("integrator", componentOut(*scene.integrator));
    if (!scene.forces.empty()) root.add("forces", componentListOut(scene.forces));
    if (!scene.colliders.empty()) root.add("colliders", componentListOut(scene.colliders));
    if (!scene.constraints.empty()) root.add("constraints", componentListOut(scene.constraints));
    if (!scene.events.empty()) {
        Out events = Out::newSequence(true);
        for (const SceneEvent& event : scene.events) events.push(eventOut(event));
        root.add("events", std::move(events));
    }
    if (!scene.tracks.empty()) {
        Out tracks = Out::newSequence(true);
        for (const SceneTrack& track : scene.tracks) tracks.push(trackOut(track));
        root.add("tracks", std::move(tracks));
    }
    std::string out;
    for (const auto& [key, value] : root.map) writeEntry(out, 0, key, value);
    return out;
}

void saveScene(const Scene& scene, const std::filesystem::path& file) {
    writeFileAtomically(file, sceneToYaml(scene));
}

}  // namespace weft
