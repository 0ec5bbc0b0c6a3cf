// Reading YAML scenes. The loader never stops at the first problem: it checks every part of
// the file it can still make sense of and reports all problems at once, each at the place
// in the file that causes it, so that an author fixes a scene in one pass.

#include "ValueGrammar.h"

#include <weft/ClothBuilder.h>
#include <weft/SceneIO.h>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace weft {

std::string Diagnostic::toString() const {
    std::string where = file;
    if (line > 0) {
        where += (where.empty() ? "" : ":") + std::to_string(line);
        if (column > 0) where += ":" + std::to_string(column);
    }
    return where.empty() ? message : where + ": " + message;
}

namespace {

std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += (text.empty() ? "" : "\n") + d.toString();
    return text;
}

}  // namespace

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

namespace {

// 1-based place in the file; 0 when unknown.
struct Where {
    int line = 0;
    int column = 0;
};

Where whereOf(const YAML::Mark& mark) {
    if (mark.is_null()) return {};
    return {mark.line + 1, mark.column + 1};
}

Where whereOf(const YAML::Node& node) {
    if (!node.IsDefined()) return {};
    return whereOf(node.Mark());
}

// Where each document of a YAML text starts; nothing else of the events is kept.
class DocumentStarts : public YAML::EventHandler {
public:
    std::vector<YAML::Mark> marks;

    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

// YAML::LoadAll, except that it returns. yaml-cpp 0.7 leaves a ',' outside any [ ] or { }
// (a text that is just `,`, or `[a]` then `,`) in place and starts an empty document at it
// again and again until memory runs out. A document that starts where the one before it
// started is that token: reported as a syntax error, before LoadAll sees the text.
std::vector<YAML::Node> loadDocuments(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    while (parser.HandleNextDocument(starts)) {
        const auto& m = starts.marks;
        if (m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos)
            throw YAML::ParserException(m.back(), "a ',' outside a [list] or a {map}");
    }
    return YAML::LoadAll(text);
}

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

std::string joinNames(const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t k = 0; k < names.size(); ++k) text += (k ? ", " : "") + names[k];
    return text;
}

// How a node looks, for "expected X, got Y".
std::string describe(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsMap()) return "a map";
    if (node.IsSequence()) return "a list";
    if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
    return "'" + node.Scalar() + "'";
}

// A quoted scalar is a string by YAML's rules, never a number or a boolean.
bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::string numberText(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

const std::vector<std::string> kTopLevelKeys = {"weft",   "name",      "cloth",       "integrator",
                                                "forces", "colliders", "constraints", "events"};
const std::vector<std::string> kClothKeys = {"grid",    "mesh",    "mass",   "vertex_mass",
                                             "density", "springs", "texture"};
const std::vector<std::string> kGridKeys = {"rows", "cols", "width", "height", "origin", "plane"};
const std::vector<std::string> kSpringsKeys = {"structural", "shear", "bend", "list"};
const std::vector<std::string> kSpringClassKeys = {"stiffness", "damping"};
const std::vector<std::string> kComponentKeys = {"type", "name", "enabled"};
const std::vector<std::string> kEventKeys = {"at", "do", "args"};

class Parser {
public:
    Parser(std::string file, const Registry& registry)
        : file_(std::move(file)), registry_(registry) {}

    Scene parse(const std::string& text);

private:
    // Reporting.
    void error(Where where, std::string message) {
        diagnostics_.push_back({file_, where.line, where.column, std::move(message)});
    }

    // Structure.
    std::optional<Fields> readMap(const YAML::Node& node, Where where, const std::string& what);
    void checkKeys(const Fields& fields, const std::vector<std::string>& valid,
                   const std::string& what);

    // Values; each reports its own problem and returns nullopt.
    std::optional<double> number(const Field& f, const std::string& what);
    std::optional<double> finiteNumber(const Field& f, const std::string& what);
    std::optional<double> positive(const Field& f, const std::string& what);
    std::optional<double> nonNegative(const Field& f, const std::string& what);
    std::optional<std::int64_t> integer(const YAML::Node& node, Where where,
                                        const std::string& what);
    std::optional<bool> boolean(const Field& f, const std::string& what);
    std::optional<std::string> text(const Field& f, const std::string& what);
    std::optional<Vec3d> vector3(const Field& f, const std::string& what, bool finite);
    std::optional<ParamValue> paramValue(const ParamSpec& spec, const Field& f,
                                         const std::string& owner);

    // The parser's message, with what usually causes it: a tab in the indentation, a bracket
    // never closed (reported where it opens), a line indented differently from its siblings.
    void reportSyntaxError(const std::string& text, const YAML::ParserException& e);

    // Sections.
    void parseVersion(const Fields& root, Where rootWhere);
    void parseCloth(const Field& f, ClothSpec& cloth);
    void parseGrid(const Field& f, GridSpec& grid);
    void parseMass(const Fields& fields, ClothSpec& cloth, std::int64_t vertexCount);
    void parseSprings(const Field& f, ClothSpec& cloth, std::int64_t vertexCount);
    void parseSpringClass(const Field* f, const std::string& name, SpringClassSpec& spec,
                          bool enabledWhenAbsent);
    void parseSpringList(const Field& f, ClothSpec& cloth, std::int64_t vertexCount);
    std::shared_ptr<Component> parseComponent(const YAML::Node& node, Where where,
                                              ComponentKind kind, const std::string& what);
    template <class T>
    void parseComponentList(const Fields& root, ComponentKind kind,
                            std::vector<std::shared_ptr<T>>& target);
    void parseEvents(const Field& f, Scene& scene);
    void addSceneProblems(const Scene& scene);

    std::string file_;
    const Registry& registry_;
    std::vector<Diagnostic> diagnostics_;

    // Where each part of the built scene came from, for the scene-level problems.
    Where rootWhere_;
    Where integratorWhere_;
    bool integratorReported_ = false;  // its absence or failure is already diagnosed
    std::map<const Component*, Where> componentWhere_;
    std::map<std::string, Where> clothWhere_;                       // "cloth", "cloth.mesh", ...
    std::map<const Component*, std::map<std::string, Where>> parameterWhere_;
    std::vector<Where> eventWhere_;  // parallel to scene.events
    // Names of components that could not be created: events naming them are not reported
    // again as naming an unknown component.
    std::set<std::string> failedNames_;
};

std::optional<Fields> Parser::readMap(const YAML::Node& node, Where where,
                                      const std::string& what) {
    if (!node.IsMap()) {
        error(node.IsNull() ? where : whereOf(node),
              what + ": expected a map, got " + describe(node));
        return std::nullopt;
    }
    Fields fields;
    for (const auto& entry : node) {
        if (!entry.first.IsScalar()) {
            error(whereOf(entry.first),
                  what + ": a key must be a plain name, got " + describe(entry.first));
            continue;
        }
        Field f{entry.first.Scalar(), entry.first, entry.second};
        if (const Field* earlier = fields.find(f.key)) {
            error(f.keyWhere(), what + ": key '" + f.key + "' appears twice (first on line " +
                                    std::to_string(earlier->keyWhere().line) + ")");
            continue;
        }
        fields.list.push_back(std::move(f));
    }
    return fields;
}

void Parser::checkKeys(const Fields& fields, const std::vector<std::string>& valid,
                       const std::string& what) {
    for (const Field& f : fields.list)
        if (std::find(valid.begin(), valid.end(), f.key) == valid.end())
            error(f.keyWhere(),
                  "unknown key '" + f.key + "' in " + what + "; valid keys: " + joinNames(valid));
}

std::optional<double> Parser::number(const Field& f, const std::string& what) {
    bool range = false;
    if (isPlainScalar(f.value))
        if (const auto value = detail::readReal(f.value.Scalar(), &range)) return value;
    if (range)
        error(f.where(), what + ": " + f.value.Scalar() + " does not fit a double");
    else
        error(f.where(), what + ": expected a number, got " + describe(f.value));
    return std::nullopt;
}

std::optional<double> Parser::finiteNumber(const Field& f, const std::string& what) {
    const auto value = number(f, what);
    if (value && !std::isfinite(*value)) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a finite number");
        return std::nullopt;
    }
    return value;
}

std::optional<double> Parser::positive(const Field& f, const std::string& what) {
    const auto value = finiteNumber(f, what);
    if (value && *value <= 0) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a number > 0");
        return std::nullopt;
    }
    return value;
}

std::optional<double> Parser::nonNegative(const Field& f, const std::string& what) {
    const auto value = finiteNumber(f, what);
    if (value && *value < 0) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a number >= 0");
        return std::nullopt;
    }
    return value;
}

std::optional<std::int64_t> Parser::integer(const YAML::Node& node, Where where,
                                            const std::string& what) {
    // An integral real (`32.0`) is an exact integer.
    if (isPlainScalar(node))
        if (const auto value = detail::readIntegral(node.Scalar())) return value;
    error(where, what + ": expected an integer, got " + describe(node));
    return std::nullopt;
}

std::optional<bool> Parser::boolean(const Field& f, const std::string& what) {
    if (isPlainScalar(f.value))
        if (const auto value = detail::readBoolean(f.value.Scalar())) return value;
    error(f.where(), what + ": expected true or false, got " + describe(f.value));
    return std::nullopt;
}

std::optional<std::string> Parser::text(const Field& f, const std::string& what) {
    if (f.value.IsScalar()) return f.value.Scalar();
    error(f.where(), what + ": expected a string, got " + describe(f.value));
    return std::nullopt;
}

std::optional<Vec3d> Parser::vector3(const Field& f, const std::string& what, bool finite) {
    if (!f.value.IsSequence() || f.value.size() != 3) {
        error(f.where(), what + ": expected three numbers [x, y, z], got " +
                             (f.value.IsSequence() ? "a list of " + std::to_string(f.value.size())
                                                   : describe(f.value)));
        return std::nullopt;
    }
    Vec3d v;
    bool ok = true;
    for (std::size_t c = 0; c < 3; ++c) {
        const Field element{f.key, f.keyNode, f.value[c]};
        const std::string elementWhat = what + "[" + std::to_string(c) + "]";
        const auto value =
            finite ? finiteNumber(element, elementWhat) : number(element, elementWhat);
        if (value)
            v[static_cast<Eigen::Index>(c)] = *value;
        else
            ok = false;
    }
    if (!ok) return std::nullopt;
    return v;
}

// The YAML value in the form the parameter's type takes; checking the value itself (range,
// finiteness, choices) is left to ParameterSet::set, whose messages every front end shares.
std::optional<ParamValue> Parser::paramValue(const ParamSpec& spec, const Field& f,
                                             const std::string& owner) {
    const std::string what = owner + "." + spec.name;
    switch (spec.type) {
    case ParamType::Bool:
        if (const auto b = boolean(f, what)) return ParamValue(*b);
        return std::nullopt;
    case ParamType::Int: {
        // A real stays a real so that checkValue can say why it is not an integer.
        if (isPlainScalar(f.value))
            if (const auto i = detail::readInteger(f.value.Scalar())) return ParamValue(*i);
        if (const auto d = number(f, what)) return ParamValue(*d);
        return std::nullopt;
    }
    case ParamType::Real:
        if (const auto d = number(f, what)) return ParamValue(*d);
        return std::nullopt;
    case ParamType::Vec3:
        if (const auto v = vector3(f, what, false)) return ParamValue(*v);
        return std::nullopt;
    case ParamType::Enum:
    case ParamType::String:
    case ParamType::File:
        if (f.value.IsNull()) {
            error(f.where(),
                  what + ": expected a string, got nothing (write \"\" for an empty one)");
            return std::nullopt;
        }
        if (const auto s = text(f, what)) return ParamValue(*s);
        return std::nullopt;
    case ParamType::IntList: {
        if (!f.value.IsSequence()) {
            error(f.where(),
                  what + ": expected a list of integers [a, b, ...], got " + describe(f.value));
            return std::nullopt;
        }
        IntList list;
        bool ok = true;
        for (std::size_t k = 0; k < f.value.size(); ++k) {
            const YAML::Node element = f.value[k];
            if (const auto i =
                    integer(element, whereOf(element), what + "[" + std::to_string(k) + "]"))
                list.push_back(*i);
            else
                ok = false;
        }
        if (!ok) return std::nullopt;
        return ParamValue(list);
    }
    }
    return std::nullopt;
}

namespace {

// The first tab in the leading whitespace of a line: YAML indents with spaces only.
std::optional<Where> tabInIndentation(const std::string& text) {
    int line = 1, column = 1;
    bool leading = true;
    for (char c : text) {
        if (c == '\n') {
            ++line;
            column = 1;
            leading = true;
            continue;
        }
        if (leading && c == '\t') return Where{line, column};
        if (c != ' ') leading = false;
        ++column;
    }
    return std::nullopt;
}

// Brackets outside quotes and comments: the first '}' or ']' that closes the wrong kind or
// none, and the innermost '{' or '[' left open at the end.
struct Brackets {
    std::optional<std::pair<Where, char>> stray;
    std::optional<std::pair<Where, char>> unclosed;
};

Brackets scanBrackets(const std::string& text) {
    Brackets result;
    std::vector<std::pair<Where, char>> open;
    int line = 1, column = 0;
    char quote = 0;        // the quote character of the scalar being read, or 0
    bool comment = false;
    char previous = '\n';
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
            comment = false;
            if (quote == '\'') quote = 0;  // a plain line break ends nothing else here
            previous = c;
            continue;
        }
        if (comment) continue;
        if (quote) {
            if (quote == '"' && c == '\\') {
                ++k;
                ++column;
            } else if (c == quote) {
                quote = 0;
            }
            previous = c;
            continue;
        }
        const bool separated = std::string(" \t\n[{,:").find(previous) != std::string::npos;
        if (c == '#' && (previous == ' ' || previous == '\t' || previous == '\n')) {
            comment = true;
        } else if ((c == '"' || c == '\'') && separated) {
            quote = c;
        } else if (c == '{' || c == '[') {
            open.push_back({Where{line, column}, c});
        } else if (c == '}' || c == ']') {
            if (!open.empty() && open.back().second == (c == '}' ? '{' : '['))
                open.pop_back();
            else if (!result.stray)
                result.stray = {Where{line, column}, c};
        }
        previous = c;
    }
    if (!open.empty()) result.unclosed = open.back();
    return result;
}

std::string whereText(Where w) {
    return "line " + std::to_string(w.line) + ", column " + std::to_string(w.column);
}

}  // namespace

void Parser::reportSyntaxError(const std::string& text, const YAML::ParserException& e) {
    const Where at = whereOf(e.mark);
    const std::string where = at.line > 0 ? " at " + whereText(at) : std::string();
    if (const auto tab = tabInIndentation(text)) {
        error(*tab, "YAML syntax error: a tab in the indentation; YAML indents with spaces only"
                    " (the parser says: " + e.msg + where + ")");
        return;
    }
    const bool flow = e.msg == YAML::ErrorMsg::END_OF_MAP_FLOW ||
                      e.msg == YAML::ErrorMsg::END_OF_SEQ_FLOW || e.msg == YAML::ErrorMsg::FLOW_END;
    const Brackets brackets = flow ? scanBrackets(text) : Brackets{};
    if (brackets.stray) {
        const char stray = brackets.stray->second;
        std::string message = std::string("YAML syntax error: this '") + stray + "' closes no '" +
                              (stray == '}' ? '{' : '[') + "'";
        if (brackets.unclosed)
            message += std::string("; the '") + brackets.unclosed->second + "' at " +
                       whereText(brackets.unclosed->first) + " is still open";
        error(brackets.stray->first, message + " (the parser says: " + e.msg + ")");
        return;
    }
    if (brackets.unclosed) {
        const char opener = brackets.unclosed->second;
        error(brackets.unclosed->first, std::string("YAML syntax error: this '") + opener +
                                            "' is never closed by a '" +
                                            (opener == '{' ? '}' : ']') + "' (the parser says: " +
                                            e.msg + where + ")");
        return;
    }
    std::string hint;
    if (e.msg == YAML::ErrorMsg::END_OF_MAP || e.msg == YAML::ErrorMsg::END_OF_SEQ)
        hint = "; check the indentation of this line: the keys of one map, and the items of one "
               "list, start in the same column";
    else if (e.msg == YAML::ErrorMsg::MAP_VALUE)
        hint = "; check the indentation, or quote a value that holds ': '";
    error(at, "YAML syntax error: " + e.msg + hint);
}

void Parser::parseVersion(const Fields& root, Where rootWhere) {
    const Field* f = root.find("weft");
    if (!f) {
        error(rootWhere, "missing `weft: " + std::to_string(kSceneFormatVersion) +
                             "` (the scene format version) at the top of the scene");
        return;
    }
    const auto version = integer(f->value, f->where(), "weft (the scene format version)");
    if (version && *version != kSceneFormatVersion)
        error(f->where(), "scene format version " + std::to_string(*version) +
                              " is not supported; this Weft reads version " +
                              std::to_string(kSceneFormatVersion));
}

void Parser::parseGrid(const Field& f, GridSpec& grid) {
    if (f.value.IsNull()) return;  // `grid:` alone: every default
    const auto fields = readMap(f.value, f.where(), "cloth.grid");
    if (!fields) return;
    checkKeys(*fields, kGridKeys, "cloth.grid");
    for (const char* key : {"rows", "cols"}) {
        const Field* g = fields->find(key);
        if (!g) continue;
        const std::string what = std::string("cloth.grid.") + key;
        const auto n = integer(g->value, g->where(), what);
        if (!n) continue;
        if (*n < 2) {
            error(g->where(),
                  what + " is " + std::to_string(*n) + "; a grid needs at least 2 " + key);
            continue;
        }
        if (*n > std::numeric_limits<Index>::max()) {
            error(g->where(), what + " is " + std::to_string(*n) + "; too many vertices");
            continue;
        }
        (std::string(key) == "rows" ? grid.rows : grid.cols) = static_cast<int>(*n);
    }
    if (static_cast<std::int64_t>(grid.rows) * grid.cols > std::numeric_limits<Index>::max())
        error(f.where(), "cloth.grid: " + std::to_string(grid.rows) + " x " +
                             std::to_string(grid.cols) + " = " +
                             std::to_string(static_cast<std::int64_t>(grid.rows) * grid.cols) +
                             " vertices are more than a cloth can index (at most " +
                             std::to_string(std::numeric_limits<Index>::max()) +
                             "), and would need about " +
                             formatBytes(gridClothBytes(grid, ClothSpec{})) + " of memory");
    if (const Field* g = fields->find("width"))
        if (const auto w = positive(*g, "cloth.grid.width")) grid.width = *w;
    if (const Field* g = fields->find("height"))
        if (const auto h = positive(*g, "cloth.grid.height")) grid.height = *h;
    if (const Field* g = fields->find("origin"))
        if (const auto o = vector3(*g, "cloth.grid.origin", true)) grid.origin = *o;
    if (const Field* g = fields->find("plane")) {
        const auto plane = text(*g, "cloth.grid.plane");
        if (plane == "xy")
            grid.plane = GridSpec::Plane::XY;
        else if (plane == "xz")
            grid.plane = GridSpec::Plane::XZ;
        else if (plane)
            error(g->where(), "cloth.grid.plane: expected xy or xz, got " + describe(g->value));
    }
}

void Parser::parseMass(const Fields& fields, ClothSpec& cloth, std::int64_t vertexCount) {
    const Field* given = nullptr;
    for (const Field& f : fields.list) {
        if (f.key != "mass" && f.key != "vertex_mass" && f.key != "density") continue;
        if (given) {
            error(f.keyWhere(), "cloth gives both `" + given->key + "` and `" + f.key +
                                    "`; give at most one of mass (total kg), vertex_mass (kg per "
                                    "vertex) and density (kg/m²)");
            continue;
        }
        given = &f;
        if (f.key == "mass") {
            if (const auto m = positive(f, "cloth.mass"))
                cloth.mass = {MassSpec::Mode::Total, *m, {}};
        } else if (f.key == "density") {
            if (const auto d = positive(f, "cloth.density"))
                cloth.mass = {MassSpec::Mode::Density, *d, {}};
        } else if (!f.value.IsSequence()) {
            if (const auto m = positive(f, "cloth.vertex_mass"))
                cloth.mass = {MassSpec::Mode::PerVertex, *m, {}};
        } else {
            MassSpec spec{MassSpec::Mode::PerVertex, cloth.mass.value, {}};
            bool ok = true;
            for (std::size_t k = 0; k < f.value.size(); ++k) {
                const auto m = positive(Field{f.key, f.keyNode, f.value[k]},
                                        "cloth.vertex_mass[" + std::to_string(k) + "]");
                if (m)
                    spec.perVertex.push_back(*m);
                else
                    ok = false;
            }
            if (spec.perVertex.empty() && ok) {
                error(f.where(), "cloth.vertex_mass: the list is empty; give one mass per vertex");
                ok = false;
            }
            if (ok && vertexCount > 0 &&
                static_cast<std::int64_t>(spec.perVertex.size()) != vertexCount) {
                error(f.where(),
                      "cloth.vertex_mass lists " + std::to_string(spec.perVertex.size()) +
                          " masses; the grid has " + std::to_string(vertexCount) + " vertices");
                ok = false;
            }
            if (ok) cloth.mass = std::move(spec);
        }
    }
}

void Parser::parseSpringClass(const Field* f, const std::string& name, SpringClassSpec& spec,
                              bool enabledWhenAbsent) {
    if (!f) {
        spec.enabled = enabledWhenAbsent;
        return;
    }
    const std::string what = "cloth.springs." + name;
    if (isPlainScalar(f->value)) {
        if (const auto on = detail::readBoolean(f->value.Scalar())) {
            spec.enabled = *on;
            return;
        }
    }
    if (!f->value.IsMap()) {
        error(f->where(), what + ": expected {stiffness: N/m, damping: N s/m} or false, got " +
                              describe(f->value));
        return;
    }
    const auto fields = readMap(f->value, f->where(), what);
    if (!fields) return;
    checkKeys(*fields, kSpringClassKeys, what);
    spec.enabled = true;
    if (const Field* k = fields->find("stiffness"))
        if (const auto v = nonNegative(*k, what + ".stiffness")) spec.stiffness = *v;
    if (const Field* c = fields->find("damping"))
        if (const auto v = nonNegative(*c, what + ".damping")) spec.damping = *v;
}

void Parser::parseSpringList(const Field& f, ClothSpec& cloth, std::int64_t vertexCount) {
    if (f.value.IsNull()) return;
    if (!f.value.IsSequence()) {
        error(f.where(),
              "cloth.springs.list: expected a list of [i, j, stiffness, rest_length] "
              "(and optionally damping), got " +
                  describe(f.value));
        return;
    }
    for (std::size_t s = 0; s < f.value.size(); ++s) {
        const YAML::Node item = f.value[s];
        const std::string what = "cloth.springs.list[" + std::to_string(s) + "]";
        if (!item.IsSequence() || item.size() < 4 || item.size() > 5) {
            error(whereOf(item), what +
                                     ": expected [i, j, stiffness, rest_length] or [i, j, "
                                     "stiffness, rest_length, damping], got " +
                                     (item.IsSequence() ? "a list of " + std::to_string(item.size())
                                                        : describe(item)));
            continue;
        }
        AuthoredSpring spring;
        bool ok = true;
        Index ends[2] = {0, 0};
        for (std::size_t e = 0; e < 2; ++e) {
            const YAML::Node node = item[e];
            const std::string endWhat = what + (e == 0 ? ".i" : ".j");
            const auto index = integer(node, whereOf(node), endWhat);
            if (!index) {
                ok = false;
            } else if (*index < 0 || (vertexCount > 0 && *index >= vertexCount)) {
                error(whereOf(node),
                      endWhat + " is " + std::to_string(*index) + "; expected a vertex index" +
                          (vertexCount > 0 ? " in [0, " + std::to_string(vertexCount - 1) + "]"
                                           : " >= 0"));
                ok = false;
            } else {
                ends[e] = static_cast<Index>(*index);
            }
        }
        if (ok && ends[0] == ends[1]) {
            error(whereOf(item), what + " joins vertex " + std::to_string(ends[0]) + " to itself");
            ok = false;
        }
        const Field stiffness{f.key, f.keyNode, item[2]};
        const Field rest{f.key, f.keyNode, item[3]};
        const auto k = nonNegative(stiffness, what + ".stiffness");
        const auto length = positive(rest, what + ".rest_length");
        std::optional<double> damping = 0.0;
        if (item.size() == 5)
            damping = nonNegative(Field{f.key, f.keyNode, item[4]}, what + ".damping");
        if (!ok || !k || !length || !damping) continue;
        spring.i = ends[0];
        spring.j = ends[1];
        spring.stiffness = *k;
        spring.restLength = *length;
        spring.damping = *damping;
        cloth.springList.push_back(spring);
    }
}

void Parser::parseSprings(const Field& f, ClothSpec& cloth, std::int64_t vertexCount) {
    if (f.value.IsNull()) return;
    const auto fields = readMap(f.value, f.where(), "cloth.springs");
    if (!fields) return;
    checkKeys(*fields, kSpringsKeys, "cloth.springs");
    // With an authored list, the cloth has exactly the springs written down: a generated
    // class joins them only when named.
    const Field* list = fields->find("list");
    parseSpringClass(fields->find("structural"), "structural", cloth.structural, !list);
    parseSpringClass(fields->find("shear"), "shear", cloth.shear, !list);
    parseSpringClass(fields->find("bend"), "bend", cloth.bend, !list);
    if (list) parseSpringList(*list, cloth, vertexCount);
}

void Parser::parseCloth(const Field& f, ClothSpec& cloth) {
    const auto fields = readMap(f.value, f.where(), "cloth");
    if (!fields) return;
    checkKeys(*fields, kClothKeys, "cloth");

    const Field* grid = fields->find("grid");
    const Field* mesh = fields->find("mesh");
    clothWhere_["cloth"] = f.keyWhere();
    for (const char* key : {"grid", "mesh", "springs", "texture", "mass", "vertex_mass", "density"})
        if (const Field* part = fields->find(key)) clothWhere_[std::string("cloth.") + key] = part->where();
    std::int64_t vertexCount = 0;  // known for a grid only
    if (grid && mesh) {
        const Field* second = fields->position(grid) > fields->position(mesh) ? grid : mesh;
        error(second->keyWhere(), "cloth has both `grid` and `mesh`; give exactly one");
    } else if (!grid && !mesh) {
        error(f.keyWhere(), "cloth needs either `grid: {rows, cols, ...}` or `mesh: FILE`");
    }
    if (grid) {
        GridSpec spec;
        const std::size_t before = diagnostics_.size();
        parseGrid(*grid, spec);
        cloth.grid = spec;
        if (diagnostics_.size() == before && !mesh)
            vertexCount = static_cast<std::int64_t>(spec.rows) * spec.cols;
    }
    if (mesh) {
        const auto path = text(*mesh, "cloth.mesh");
        if (path && path->empty())
            error(mesh->where(), "cloth.mesh: the file name is empty");
        else if (path)
            cloth.mesh = *path;
    }
    parseMass(*fields, cloth, vertexCount);
    if (const Field* springs = fields->find("springs")) parseSprings(*springs, cloth, vertexCount);
    if (const Field* texture = fields->find("texture"))
        if (const auto path = text(*texture, "cloth.texture")) cloth.texture = *path;
}

std::shared_ptr<Component> Parser::parseComponent(const YAML::Node& node, Where where,
                                                  ComponentKind kind, const std::string& what) {
    const std::string kindName = componentKindName(kind);
    auto validTypes = [&] {
        std::vector<std::string> names;
        for (const ComponentInfo* info : registry_.components(kind)) names.push_back(info->type);
        return names.empty() ? std::string("none are loaded") : joinNames(names);
    };
    if (!node.IsMap()) {
        error(node.IsNull() ? where : whereOf(node),
              what + ": expected a map {type: ..., parameters}, got " + describe(node));
        return nullptr;
    }
    const auto fields = readMap(node, where, what);
    if (!fields) return nullptr;

    const Field* typeField = fields->find("type");
    if (!typeField) {
        error(whereOf(node),
              what + " has no `type`; valid " + kindName + " types: " + validTypes());
        return nullptr;
    }
    const auto type = text(*typeField, what + ".type");
    if (!type) return nullptr;

    std::optional<std::string> name;
    if (const Field* nameField = fields->find("name")) {
        name = text(*nameField, what + ".name");
        if (name && (name->empty() || name->find_first_of(". =\t") != std::string::npos)) {
            error(nameField->where(),
                  what + ".name '" + *name +
                      "': a component name is a word without '.', '=' or spaces "
                      "(it is written NAME.PARAM in --set and events)");
            name.reset();
        }
    }

    std::shared_ptr<Component> component;
    try {
        component = registry_.create(*type, kind);
    } catch (const UnknownTypeError& e) {
        // The type may be missing because its plugin did not load: say which files failed.
        std::string message = e.what();
        std::vector<std::string> failed;
        for (const PluginFileInfo& file : registry_.files())
            if (file.status != PluginStatus::Loaded)
                failed.push_back(file.file.string() + " (" + pluginStatusName(file.status) +
                                 (file.message.empty() ? "" : ": " + file.message) + ")");
        if (!registry_.find(*type) && !failed.empty())
            message += "; plugin files that did not load: " + joinNames(failed);
        error(typeField->where(), message);
        failedNames_.insert(name ? *name : *type);
        return nullptr;
    } catch (...) {
        // The plugin's own code (its constructor) threw: the type exists but cannot be made.
        std::string reason = "an exception that is not a std::exception";
        try {
            throw;
        } catch (const std::exception& e) {
            reason = e.what();
        } catch (...) {
        }
        const std::string origin = registry_.originOf(*type);
        error(typeField->where(), what + ": creating a '" + *type + "'" +
                                      (origin.empty() ? "" : " (from " + origin + ")") +
                                      " failed: its constructor threw: " + reason);
        failedNames_.insert(name ? *name : *type);
        return nullptr;
    }
    if (name) component->setName(*name);
    componentWhere_[component.get()] =
        fields->find("name") && name ? fields->find("name")->where() : typeField->where();

    if (const Field* enabledField = fields->find("enabled"))
        if (const auto on = boolean(*enabledField, component->name() + ".enabled"))
            component->setEnabled(*on);

    ParameterSet& params = component->params();
    for (const Field& f : fields->list) {
        if (std::find(kComponentKeys.begin(), kComponentKeys.end(), f.key) != kComponentKeys.end())
            continue;
        const Parameter* parameter = params.find(f.key);
        if (!parameter) {
            const auto names = params.names();
            const std::string who =
                component->hasExplicitName() ? component->name() + " (" + *type + ")" : *type;
            error(f.keyWhere(), who + " has no parameter '" + f.key + "'; " +
                                    (names.empty() ? std::string("it has no parameters")
                                                   : "its parameters are " + joinNames(names)) +
                                    " (besides type, name, enabled)");
            continue;
        }
        parameterWhere_[component.get()][f.key] = f.where();
        const auto value = paramValue(parameter->spec, f, component->name());
        if (!value) continue;
        try {
            params.set(f.key, *value);
        } catch (const ParameterError& e) {
            error(f.where(), e.what());
        }
    }
    return component;
}

template <class T>
void Parser::parseComponentList(const Fields& root, ComponentKind kind,
                                std::vector<std::shared_ptr<T>>& target) {
    const std::string key = componentKindListKey(kind);
    const Field* f = root.find(key);
    if (!f || f->value.IsNull()) return;
    if (!f->value.IsSequence()) {
        error(f->where(),
              key + ": expected a list of components (- {type: ...}), got " + describe(f->value));
        return;
    }
    for (std::size_t k = 0; k < f->value.size(); ++k) {
        const YAML::Node item = f->value[k];
        auto component =
            parseComponent(item, whereOf(item), kind, key + "[" + std::to_string(k) + "]");
        if (!component) continue;
        auto typed = std::dynamic_pointer_cast<T>(component);
        if (!typed) {
            error(whereOf(item), key + "[" + std::to_string(k) + "]: '" + component->type() +
                                     "' does not derive from the " + componentKindName(kind) +
                                     " class");
            continue;
        }
        target.push_back(std::move(typed));
    }
}

void Parser::parseEvents(const Field& f, Scene& scene) {
    if (f.value.IsNull()) return;
    if (!f.value.IsSequence()) {
        error(f.where(), "events: expected a list of {at: SECONDS, do: COMPONENT.ACTION}, got " +
                             describe(f.value));
        return;
    }
    for (std::size_t k = 0; k < f.value.size(); ++k) {
        const YAML::Node item = f.value[k];
        const std::string what = "events[" + std::to_string(k) + "]";
        const auto fields = readMap(item, whereOf(item), what);
        if (!fields) continue;
        checkKeys(*fields, kEventKeys, what);
        SceneEvent event;
        bool ok = true;

        if (const Field* at = fields->find("at")) {
            const auto seconds = nonNegative(*at, what + ".at");
            if (seconds)
                event.at = *seconds;
            else
                ok = false;
        } else {
            error(whereOf(item), what + " has no `at` (the time in simulated seconds)");
            ok = false;
        }

        const Field* doField = fields->find("do");
        if (doField) {
            const auto target = text(*doField, what + ".do");
            const auto dot = target ? target->find('.') : std::string::npos;
            if (target && (dot == std::string::npos || dot == 0 || dot + 1 == target->size())) {
                error(doField->where(),
                      what + ".do: expected COMPONENT.ACTION (like pins.release), got " +
                          describe(doField->value));
                ok = false;
            } else if (target) {
                event.component = target->substr(0, dot);
                event.action = target->substr(dot + 1);
            } else {
                ok = false;
            }
        } else {
            error(whereOf(item), what + " has no `do` (COMPONENT.ACTION, like pins.release)");
            ok = false;
        }

        if (const Field* argsField = fields->find("args")) {
            const auto args = argsField->value.IsNull()
                                  ? std::optional<Fields>(Fields{})
                                  : readMap(argsField->value, argsField->where(), what + ".args");
            // Without the component or the action there is nothing to check the arguments
            // against; that problem is reported on its own.
            const Component* target = ok ? scene.find(event.component) : nullptr;
            const Action* action = target ? target->findAction(event.action) : nullptr;
            if (args && action) {
                const std::string owner = event.component + "." + event.action;
                for (const Field& a : args->list) {
                    const auto spec =
                        std::find_if(action->args.begin(), action->args.end(),
                                     [&](const ParamSpec& s) { return s.name == a.key; });
                    if (spec == action->args.end()) {
                        std::vector<std::string> names;
                        for (const ParamSpec& s : action->args) names.push_back(s.name);
                        error(a.keyWhere(),
                              owner + " has no argument '" + a.key + "'; " +
                                  (names.empty() ? std::string("it takes none")
                                                 : "its arguments are " + joinNames(names)));
                        continue;
                    }
                    const auto value = paramValue(*spec, a, owner);
                    if (!value) continue;
                    try {
                        event.args[a.key] = checkValue(*spec, *value, owner);
                    } catch (const ParameterError& e) {
                        error(a.where(), e.what());
                    }
                }
            }
        }
        if (!ok) continue;
        scene.events.push_back(std::move(event));
        eventWhere_.push_back(doField->where());
    }
}

// Scene::problems() is the one judge of a sound scene; each problem says what it concerns,
// and the parser knows where that was written.
void Parser::addSceneProblems(const Scene& scene) {
    auto at = [&](const Component* c) {
        const auto it = componentWhere_.find(c);
        return it == componentWhere_.end() ? rootWhere_ : it->second;
    };
    for (const SceneProblem& problem : scene.problems()) {
        switch (problem.kind) {
        case SceneProblem::Kind::NoIntegrator:
            // Said already when the key is missing or its component could not be made.
            if (!integratorReported_) error(integratorWhere_, problem.message);
            break;
        case SceneProblem::Kind::DuplicateName:
            error(at(problem.component), problem.message);
            break;
        case SceneProblem::Kind::UnknownTarget:
            // An event naming a component that could not be made says nothing new.
            if (failedNames_.count(scene.events[*problem.event].component)) break;
            [[fallthrough]];
        case SceneProblem::Kind::UnknownAction:
            error(eventWhere_[*problem.event], problem.message);
            break;
        }
    }
}

Scene Parser::parse(const std::string& text) {
    Scene scene;
    scene.file = file_;

    std::vector<YAML::Node> documents;
    try {
        documents = loadDocuments(text);
    } catch (const YAML::ParserException& e) {
        reportSyntaxError(text, e);
        throw SceneError(std::move(diagnostics_));
    } catch (const YAML::Exception& e) {
        error(whereOf(e.mark), "cannot read YAML: " + e.msg);
        throw SceneError(std::move(diagnostics_));
    }
    if (documents.empty() || documents.front().IsNull()) {
        error({}, "the scene is empty; it needs at least `weft: " +
                      std::to_string(kSceneFormatVersion) + "`, `cloth` and `integrator`");
        throw SceneError(std::move(diagnostics_));
    }
    if (documents.size() > 1)
        error(whereOf(documents[1]),
              "a scene file holds one YAML document; a second one starts here");

    const YAML::Node& root = documents.front();
    rootWhere_ = whereOf(root);
    const auto fields = readMap(root, rootWhere_, "the scene");
    if (!fields) throw SceneError(std::move(diagnostics_));
    checkKeys(*fields, kTopLevelKeys, "the scene");

    parseVersion(*fields, rootWhere_);
    if (const Field* f = fields->find("name"))
        if (const auto name = this->text(*f, "name")) scene.name = *name;

    if (const Field* f = fields->find("cloth"))
        parseCloth(*f, scene.cloth);
    else
        error(rootWhere_, "missing `cloth` (a grid or a mesh, with its masses and springs)");

    if (const Field* f = fields->find("integrator")) {
        integratorWhere_ = f->where();
        const std::size_t before = diagnostics_.size();
        auto component =
            parseComponent(f->value, f->where(), ComponentKind::Integrator, "integrator");
        scene.integrator = std::dynamic_pointer_cast<Integrator>(component);
        if (component && !scene.integrator)
            error(f->where(), "integrator: '" + component->type() +
                                  "' does not derive from the integrator class");
        integratorReported_ = !scene.integrator && diagnostics_.size() > before;
    } else {
        error(rootWhere_,
              "missing `integrator` (for example {type: semi_implicit_euler, dt: 0.001})");
        integratorReported_ = true;
    }
    parseComponentList(*fields, ComponentKind::Force, scene.forces);
    parseComponentList(*fields, ComponentKind::Collider, scene.colliders);
    parseComponentList(*fields, ComponentKind::Constraint, scene.constraints);
    if (const Field* f = fields->find("events")) parseEvents(*f, scene);

    addSceneProblems(scene);

    if (!diagnostics_.empty()) {
        // The sections are read in a fixed order; the author reads the file top to bottom.
        std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                         [](const Diagnostic& a, const Diagnostic& b) {
                             return a.line != b.line ? a.line < b.line : a.column < b.column;
                         });
        throw SceneError(std::move(diagnostics_));
    }
    auto located = [](Where w) { return SourceLocation{w.line, w.column}; };
    for (const auto& [key, where] : clothWhere_) scene.sourceLocations[key] = located(where);
    for (Component* c : scene.components()) {
        if (const auto it = componentWhere_.find(c); it != componentWhere_.end())
            scene.sourceLocations[c->name()] = located(it->second);
        if (const auto it = parameterWhere_.find(c); it != parameterWhere_.end())
            for (const auto& [param, where] : it->second)
                scene.sourceLocations[c->name() + "." + param] = located(where);
    }
    return scene;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file, const Registry& registry) {
    return Parser(file, registry).parse(text);
}

Scene loadScene(const std::filesystem::path& file, const Registry& registry) {
    std::error_code error;
    if (std::filesystem::is_directory(file, error))
        throw SceneError(
            {{file.string(), 0, 0, "cannot read the scene: it is a folder, not a file"}});
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const std::string reason = std::strerror(errno);
        throw SceneError({{file.string(), 0, 0, "cannot read the scene file: " + reason}});
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw SceneError({{file.string(), 0, 0, "cannot read the scene file: read failed"}});
    return parseScene(text.str(), file.string(), registry);
}

}  // namespace weft
