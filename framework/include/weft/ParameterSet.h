#pragma once
// The parameters of one component, declared in its constructor and bound to its members:
//
//     params().real("dt", dt_, 1e-3).range(1e-6, 0.1).unit("s").help("Time step.");
//     params().enumeration("response", response_, {"stop", "contact"}, Kind::Stop)
//         .oldSpelling("seed", "stop");
//
// Every write goes through set(), which validates and bumps the revision counter, so a
// panel can notice a value changed behind its back (by the simulation, or by an undo).

#include <weft/Parameter.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace weft {

class ParameterSet;

// Fluent access to the spec of the parameter just declared.
class ParamBuilder {
public:
    ParamBuilder(ParameterSet& set, std::size_t index) : set_(set), index_(index) {}
    ParamBuilder& range(double min, double max);
    ParamBuilder& min(double min);
    ParamBuilder& max(double max);
    ParamBuilder& unit(std::string unit);
    ParamBuilder& group(std::string group);
    ParamBuilder& help(std::string help);
    ParamBuilder& filter(std::string fileFilter);
    // An enum's choice that was once spelled `old`: set() still takes that spelling for
    // `choice`, so that older scenes load, and keeps a note saying so (ParameterSet::notes).
    // Only `choice` is listed and written back.
    ParamBuilder& oldSpelling(std::string old, std::string choice);

private:
    ParamSpec& spec();
    ParameterSet& set_;
    std::size_t index_;
};

class ParameterSet {
public:
    // Name used in messages: the component's name.
    void setOwner(std::string owner) { owner_ = std::move(owner); }
    const std::string& owner() const { return owner_; }

    // Declarations. Each stores the default into the member at once.
    ParamBuilder boolean(const std::string& name, bool& target, bool def);
    ParamBuilder integer(const std::string& name, int& target, int def);
    ParamBuilder real(const std::string& name, double& target, double def);
    ParamBuilder vec3(const std::string& name, Vec3d& target, const Vec3d& def);
    ParamBuilder string(const std::string& name, std::string& target, std::string def);
    ParamBuilder file(const std::string& name, std::string& target, std::string def);
    ParamBuilder intList(const std::string& name, IntList& target, IntList def);
    // An enum member of any C++ enum type whose values are 0..choices.size()-1.
    template <class E>
    ParamBuilder enumeration(const std::string& name, E& target, std::vector<std::string> choices,
                             E def) {
        return declareEnum(
            name, std::move(choices), static_cast<int>(def),
            [&target] { return static_cast<int>(target); },
            [&target](int v) { target = static_cast<E>(v); });
    }
    // A parameter whose value lives elsewhere (computed, or shared with other state).
    ParamBuilder custom(ParamSpec spec, std::function<ParamValue()> get,
                        std::function<void(const ParamValue&)> set);

    const std::vector<Parameter>& all() const { return params_; }
    const Parameter* find(const std::string& name) const;
    bool contains(const std::string& name) const { return find(name) != nullptr; }
    std::vector<std::string> names() const;

    ParamValue get(const std::string& name) const;  // throws ParameterError for a bad name
    void set(const std::string& name, const ParamValue& value);  // validates, then writes
    void setFromString(const std::string& name, const std::string& text);
    void resetToDefaults();

    // Typed reads for code that knows the parameter (tests, front ends).
    double getReal(const std::string& name) const;
    std::int64_t getInt(const std::string& name) const;
    bool getBool(const std::string& name) const;
    Vec3d getVec3(const std::string& name) const;
    std::string getString(const std::string& name) const;  // String, File and Enum
    IntList getIntList(const std::string& name) const;

    // Bumped on every successful set() and by touch(); starts at 0.
    std::uint64_t revision() const { return revision_; }
    // For a component that changed a parameter's member directly (pins moved by an action).
    void touch() { ++revision_; }

    // What a front end should tell the user about the values set: one note for each enum
    // whose value was last given by an old spelling, with the parameter it concerns (so that
    // a loader can place it) and its text, "OWNER.NAME: 'seed' is the old name of 'stop';
    // ...". Setting the current spelling, or resetting, drops the parameter's note.
    struct Note {
        std::string parameter;
        std::string text;
    };
    std::vector<Note> notes() const;

private:
    friend class ParamBuilder;
    ParamBuilder add(Parameter parameter);
    ParamBuilder declareEnum(const std::string& name, std::vector<std::string> choices, int def,
                             std::function<int()> get, std::function<void(int)> set);
    const Parameter& require(const std::string& name) const;

    struct OldSpelling {
        std::string parameter, old, choice;
    };
    // The old spelling that `value` is for parameter `name`, or nullptr.
    const OldSpelling* findOldSpelling(const std::string& name, const ParamValue& value) const;
    void noteSpelling(const std::string& name, const OldSpelling* used);

    std::string owner_;
    std::vector<Parameter> params_;
    std::uint64_t revision_ = 0;
    std::vector<OldSpelling> oldSpellings_;
    std::vector<OldSpelling> used_;  // the old spellings that gave current values
};

}  // namespace weft
