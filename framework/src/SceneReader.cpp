// The readers of maps and values that every section of the scene loader uses. The text of a
// scalar is read by the grammar that `--set` and the editor use too (ValueGrammar.h); what
// is YAML's alone is here: quoting, lists and maps, and the messages that point into the file.

#include "SceneReader.h"

#include "ValueGrammar.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace weft::detail {

namespace {

std::string numberText(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

}  // namespace

std::optional<Fields> SceneReader::readMap(const YAML::Node& node, Where where,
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

void SceneReader::checkKeys(const Fields& fields, const std::vector<std::string>& valid,
                            const std::string& what) {
    for (const Field& f : fields.list)
        if (std::find(valid.begin(), valid.end(), f.key) == valid.end())
            error(f.keyWhere(),
                  "unknown key '" + f.key + "' in " + what + "; valid keys: " + joinNames(valid));
}

std::optional<double> SceneReader::number(const Field& f, const std::string& what) {
    bool range = false;
    if (isPlainScalar(f.value))
        if (const auto value = readReal(f.value.Scalar(), &range)) return value;
    if (range)
        error(f.where(), what + ": " + f.value.Scalar() + " does not fit a double");
    else
        error(f.where(), what + ": expected a number, got " + describe(f.value));
    return std::nullopt;
}

std::optional<double> SceneReader::finiteNumber(const Field& f, const std::string& what) {
    const auto value = number(f, what);
    if (value && !std::isfinite(*value)) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a finite number");
        return std::nullopt;
    }
    return value;
}

std::optional<double> SceneReader::positive(const Field& f, const std::string& what) {
    const auto value = finiteNumber(f, what);
    if (value && *value <= 0) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a number > 0");
        return std::nullopt;
    }
    return value;
}

std::optional<double> SceneReader::nonNegative(const Field& f, const std::string& what) {
    const auto value = finiteNumber(f, what);
    if (value && *value < 0) {
        error(f.where(), what + " is " + numberText(*value) + "; expected a number >= 0");
        return std::nullopt;
    }
    return value;
}

std::optional<std::int64_t> SceneReader::integer(const YAML::Node& node, Where where,
                                                 const std::string& what) {
    // An integral real (`32.0`) is an exact integer.
    if (isPlainScalar(node))
        if (const auto value = readIntegral(node.Scalar())) return value;
    error(where, what + ": expected an integer, got " + describe(node));
    return std::nullopt;
}

std::optional<bool> SceneReader::boolean(const Field& f, const std::string& what) {
    if (isPlainScalar(f.value))
        if (const auto value = readBoolean(f.value.Scalar())) return value;
    error(f.where(), what + ": expected true or false, got " + describe(f.value));
    return std::nullopt;
}

std::optional<std::string> SceneReader::text(const Field& f, const std::string& what) {
    if (f.value.IsScalar()) return f.value.Scalar();
    error(f.where(), what + ": expected a string, got " + describe(f.value));
    return std::nullopt;
}

std::optional<Vec3d> SceneReader::vector3(const Field& f, const std::string& what, bool finite) {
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
std::optional<ParamValue> SceneReader::paramValue(const ParamSpec& spec, const Field& f,
                                                  const std::string& owner) {
    const std::string what = owner + "." + spec.name;
    switch (spec.type) {
    case ParamType::Bool:
        if (const auto b = boolean(f, what)) return ParamValue(*b);
        return std::nullopt;
    case ParamType::Int: {
        // A real stays a real so that checkValue can say why it is not an integer.
        if (isPlainScalar(f.value))
            if (const auto i = readInteger(f.value.Scalar())) return ParamValue(*i);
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

}  // namespace weft::detail
