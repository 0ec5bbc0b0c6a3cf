#pragma once
// Parameter reflection: what a component declares once, and what YAML, `--set`,
// `weft plugins` and the editor's panels all read and write through.

#include <weft/Types.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace weft {

enum class ParamType { Bool, Int, Real, Vec3, Enum, String, File, IntList };

const char* paramTypeName(ParamType type);  // "bool", "int", "real", "vec3", ...

using IntList = std::vector<std::int64_t>;

// A parameter value. Enum values are the choice's name, File values a path string.
using ParamValue = std::variant<bool, std::int64_t, double, Vec3d, std::string, IntList>;

// Thrown for a value that does not fit a parameter, or a name that does not exist. It names
// the component and the parameter it concerns as fields, so that a front end places it in
// the scene file without reading the message: what() is "component.parameter: detail".
class ParameterError : public std::runtime_error {
public:
    // A message alone, for a problem that concerns no one component. A plugin written before
    // the fields existed may still start it with `NAME.PARAM: `; Simulation reads that
    // prefix back into the fields when such an error leaves attach().
    explicit ParameterError(const std::string& message);
    // what() reads "component.parameter: detail"; an empty component or parameter is left
    // out with its '.' ("parameter: detail", "component: detail"). For an action, parameter
    // is the action's name, or ACTION.ARGUMENT for one of its arguments.
    ParameterError(std::string component, std::string parameter, const std::string& detail);

    const std::string& component() const { return fields_->component; }
    const std::string& parameter() const { return fields_->parameter; }
    // The message without its "component.parameter: "; the whole message when it has no
    // fields.
    const std::string& detail() const { return fields_->detail; }

private:
    // Shared, so that copying the exception (as throwing does) cannot throw.
    struct Fields {
        std::string component, parameter, detail;
    };
    std::shared_ptr<const Fields> fields_;
};

// What a parameter is: everything but where its value lives.
struct ParamSpec {
    std::string name;
    ParamType type = ParamType::Real;
    ParamValue defaultValue = 0.0;
    std::optional<double> min, max;    // Int, Real (and each IntList element)
    std::string unit;                  // "s", "N/m", "kg", ...
    std::string group;                 // panel section
    std::string help;                  // one sentence
    std::vector<std::string> choices;  // Enum
    std::string fileFilter;            // File: "Images (*.png *.jpg)"
};

// Checks a value against a spec (type, finiteness, range, choice) and converts it where the
// conversion is exact (an integer given for a real). Returns the value to store, or throws
// ParameterError whose message starts with `owner.name`. `owner` is the component's name, or
// NAME.ACTION for an action's argument (the error's parameter is then ACTION.ARGUMENT).
ParamValue checkValue(const ParamSpec& spec, const ParamValue& value, const std::string& owner);

// Parses the command line's text form of a value: "true", "3", "0.5", "1,2,3" or
// "[1, 2, 3]" for vec3 and lists, a plain word for enums and strings.
ParamValue parseValue(const ParamSpec& spec, const std::string& text, const std::string& owner);

// Text form of a value, as `weft plugins` and messages show it.
std::string formatValue(const ParamValue& value);

struct Parameter {
    ParamSpec spec;
    std::function<ParamValue()> get;
    std::function<void(const ParamValue&)> set;  // receives an already checked value
};

}  // namespace weft
