#include <weft/Parameter.h>

#include "ValueGrammar.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace weft {

const char* paramTypeName(ParamType type) {
    switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Real: return "real";
    case ParamType::Vec3: return "vec3";
    case ParamType::Enum: return "enum";
    case ParamType::String: return "string";
    case ParamType::File: return "file";
    case ParamType::IntList: return "int_list";
    }
    return "unknown";
}

namespace {

std::string errorText(const std::string& component, const std::string& parameter,
                      const std::string& detail) {
    std::string key = component.empty() || parameter.empty() ? component + parameter
                                                             : component + "." + parameter;
    return key.empty() ? detail : key + ": " + detail;
}

}  // namespace

ParameterError::ParameterError(const std::string& message)
    : std::runtime_error(message),
      fields_(std::make_shared<const Fields>(Fields{{}, {}, message})) {}

ParameterError::ParameterError(std::string component, std::string parameter,
                               const std::string& detail)
    : std::runtime_error(errorText(component, parameter, detail)),
      fields_(std::make_shared<const Fields>(Fields{std::move(component), std::move(parameter),
                                                    detail})) {}

namespace {

std::string formatNumber(double value) {
    std::ostringstream out;
    out << std::setprecision(15) << value;
    return out.str();
}

// `owner` is a component's name or NAME.ACTION (component names hold no '.'): the action's
// name goes with the argument, so that the error's component is the component.
[[noreturn]] void fail(const ParamSpec& spec, const std::string& owner, const std::string& what) {
    const auto dot = owner.find('.');
    if (dot == std::string::npos) throw ParameterError(owner, spec.name, what);
    throw ParameterError(owner.substr(0, dot), owner.substr(dot + 1) + "." + spec.name, what);
}

std::string rangeText(const ParamSpec& spec) {
    if (spec.min && spec.max)
        return "[" + formatNumber(*spec.min) + ", " + formatNumber(*spec.max) + "]";
    if (spec.min) return "at least " + formatNumber(*spec.min);
    if (spec.max) return "at most " + formatNumber(*spec.max);
    return "";
}

void checkRange(const ParamSpec& spec, double value, const std::string& owner,
                const std::string& what) {
    if (!std::isfinite(value))
        fail(spec, owner, what + " is " + formatNumber(value) + ", not a finite number");
    if ((spec.min && value < *spec.min) || (spec.max && value > *spec.max))
        fail(spec, owner,
             what + " " + formatNumber(value) + " is out of range: " + rangeText(spec));
}

const char* valueKindName(const ParamValue& value) {
    switch (value.index()) {
    case 0: return "a boolean";
    case 1: return "an integer";
    case 2: return "a real number";
    case 3: return "a vector";
    case 4: return "a string";
    case 5: return "a list of integers";
    }
    return "a value";
}

std::string expectedText(const ParamSpec& spec) {
    switch (spec.type) {
    case ParamType::Bool: return "true or false";
    case ParamType::Int: return "an integer";
    case ParamType::Real: return "a real number";
    case ParamType::Vec3: return "three numbers [x, y, z]";
    case ParamType::Enum: {
        std::string text = "one of";
        for (std::size_t c = 0; c < spec.choices.size(); ++c)
            text += (c ? ", " : " ") + spec.choices[c];
        return text;
    }
    case ParamType::String: return "a string";
    case ParamType::File: return "a file path";
    case ParamType::IntList: return "a list of integers";
    }
    return "a value";
}

[[noreturn]] void failType(const ParamSpec& spec, const ParamValue& value,
                           const std::string& owner) {
    fail(spec, owner,
         std::string("expected ") + expectedText(spec) + ", got " + valueKindName(value));
}

}  // namespace

ParamValue checkValue(const ParamSpec& spec, const ParamValue& value, const std::string& owner) {
    switch (spec.type) {
    case ParamType::Bool:
        if (!std::holds_alternative<bool>(value)) failType(spec, value, owner);
        return value;
    case ParamType::Int: {
        std::int64_t n = 0;
        if (const auto* i = std::get_if<std::int64_t>(&value)) {
            n = *i;
        } else if (const auto* d = std::get_if<double>(&value)) {
            if (!std::isfinite(*d) || std::floor(*d) != *d || std::abs(*d) > 9.0e15)
                fail(spec, owner, formatNumber(*d) + " is not an integer");
            n = static_cast<std::int64_t>(*d);
        } else {
            failType(spec, value, owner);
        }
        checkRange(spec, static_cast<double>(n), owner, "value");
        return n;
    }
    case ParamType::Real: {
        double d = 0;
        if (const auto* r = std::get_if<double>(&value))
            d = *r;
        else if (const auto* i = std::get_if<std::int64_t>(&value))
            d = static_cast<double>(*i);
        else
            failType(spec, value, owner);
        checkRange(spec, d, owner, "value");
        return d;
    }
    case ParamType::Vec3: {
        const auto* vec = std::get_if<Vec3d>(&value);
        if (!vec) failType(spec, value, owner);
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite((*vec)[c]))
                fail(spec, owner,
                     "component " + std::to_string(c) + " is " + formatNumber((*vec)[c]) +
                         ", not a finite number");
        return value;
    }
    case ParamType::Enum: {
        const auto* s = std::get_if<std::string>(&value);
        if (!s) failType(spec, value, owner);
        if (std::find(spec.choices.begin(), spec.choices.end(), *s) == spec.choices.end())
            fail(spec, owner, "'" + *s + "' is not " + expectedText(spec));
        return value;
    }
    case ParamType::String:
    case ParamType::File:
        if (!std::holds_alternative<std::string>(value)) failType(spec, value, owner);
        return value;
    case ParamType::IntList: {
        const auto* list = std::get_if<IntList>(&value);
        if (!list) failType(spec, value, owner);
        for (std::int64_t n : *list) checkRange(spec, static_cast<double>(n), owner, "element");
        return value;
    }
    }
    failType(spec, value, owner);
}

// The command line's and the editor's text, read by the grammar the YAML loader reads
// scalars by (ValueGrammar.h); a list is written on one line.
ParamValue parseValue(const ParamSpec& spec, const std::string& text, const std::string& owner) {
    const std::string t = detail::trimmed(text);
    auto bad = [&]() -> ParamValue {
        fail(spec, owner, "cannot read '" + text + "' as " + expectedText(spec));
    };
    switch (spec.type) {
    case ParamType::Bool:
        if (const auto b = detail::readBoolean(t)) return checkValue(spec, *b, owner);
        return bad();
    case ParamType::Int:
        // A real stays a real so that checkValue can say why it is not an integer.
        if (const auto i = detail::readInteger(t)) return checkValue(spec, *i, owner);
        [[fallthrough]];
    case ParamType::Real: {
        const auto d = detail::readReal(t);
        if (!d) return bad();
        return checkValue(spec, *d, owner);
    }
    case ParamType::Vec3: {
        const auto items = detail::listItems(t);
        if (items.size() != 3) return bad();
        Vec3d v;
        for (int c = 0; c < 3; ++c) {
            const auto d = detail::readReal(items[static_cast<std::size_t>(c)]);
            if (!d) return bad();
            v[c] = *d;
        }
        return checkValue(spec, v, owner);
    }
    case ParamType::IntList: {
        IntList list;
        for (const std::string& item : detail::listItems(t)) {
            const auto i = detail::readIntegral(item);
            if (!i) return bad();
            list.push_back(*i);
        }
        return checkValue(spec, list, owner);
    }
    case ParamType::Enum:
    case ParamType::String:
    case ParamType::File: return checkValue(spec, t, owner);
    }
    return bad();
}

std::string formatValue(const ParamValue& value) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const { return formatNumber(d); }
        std::string operator()(const Vec3d& v) const {
            return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " +
                   formatNumber(v.z()) + "]";
        }
        std::string operator()(const std::string& s) const { return s; }
        std::string operator()(const IntList& list) const {
            std::string text = "[";
            for (std::size_t k = 0; k < list.size(); ++k)
                text += (k ? ", " : "") + std::to_string(list[k]);
            return text + "]";
        }
    };
    return std::visit(Visitor{}, value);
}

}  // namespace weft
