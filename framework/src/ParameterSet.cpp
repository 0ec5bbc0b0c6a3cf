#include <weft/ParameterSet.h>

#include <algorithm>
#include <stdexcept>

namespace weft {

ParamSpec& ParamBuilder::spec() { return set_.params_[index_].spec; }

ParamBuilder& ParamBuilder::range(double min, double max) {
    spec().min = min;
    spec().max = max;
    return *this;
}
ParamBuilder& ParamBuilder::min(double min) {
    spec().min = min;
    return *this;
}
ParamBuilder& ParamBuilder::max(double max) {
    spec().max = max;
    return *this;
}
ParamBuilder& ParamBuilder::unit(std::string unit) {
    spec().unit = std::move(unit);
    return *this;
}
ParamBuilder& ParamBuilder::group(std::string group) {
    spec().group = std::move(group);
    return *this;
}
ParamBuilder& ParamBuilder::help(std::string help) {
    spec().help = std::move(help);
    return *this;
}
ParamBuilder& ParamBuilder::filter(std::string fileFilter) {
    spec().fileFilter = std::move(fileFilter);
    return *this;
}

ParamBuilder& ParamBuilder::oldSpelling(std::string old, std::string choice) {
    const ParamSpec& s = spec();
    auto isChoice = [&s](const std::string& name) {
        return std::find(s.choices.begin(), s.choices.end(), name) != s.choices.end();
    };
    if (s.type != ParamType::Enum || !isChoice(choice) || isChoice(old))
        throw std::logic_error("parameter '" + s.name + "': '" + old +
                               "' cannot be an old spelling of its choice '" + choice + "'");
    set_.oldSpellings_.push_back({s.name, std::move(old), std::move(choice)});
    return *this;
}

ParamBuilder ParameterSet::add(Parameter parameter) {
    if (find(parameter.spec.name))
        throw std::logic_error("parameter '" + parameter.spec.name + "' declared twice");
    params_.push_back(std::move(parameter));
    return ParamBuilder(*this, params_.size() - 1);
}

namespace {
ParamSpec makeSpec(const std::string& name, ParamType type, ParamValue def) {
    ParamSpec spec;
    spec.name = name;
    spec.type = type;
    spec.defaultValue = std::move(def);
    return spec;
}
}  // namespace

ParamBuilder ParameterSet::boolean(const std::string& name, bool& target, bool def) {
    target = def;
    return add({makeSpec(name, ParamType::Bool, def), [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<bool>(v); }});
}

ParamBuilder ParameterSet::integer(const std::string& name, int& target, int def) {
    target = def;
    return add({makeSpec(name, ParamType::Int, std::int64_t(def)),
                [&target] { return ParamValue(std::int64_t(target)); },
                [&target](const ParamValue& v) {
                    target = static_cast<int>(std::get<std::int64_t>(v));
                }});
}

ParamBuilder ParameterSet::real(const std::string& name, double& target, double def) {
    target = def;
    return add({makeSpec(name, ParamType::Real, def), [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<double>(v); }});
}

ParamBuilder ParameterSet::vec3(const std::string& name, Vec3d& target, const Vec3d& def) {
    target = def;
    return add({makeSpec(name, ParamType::Vec3, def), [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<Vec3d>(v); }});
}

ParamBuilder ParameterSet::string(const std::string& name, std::string& target, std::string def) {
    target = def;
    return add({makeSpec(name, ParamType::String, std::move(def)),
                [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<std::string>(v); }});
}

ParamBuilder ParameterSet::file(const std::string& name, std::string& target, std::string def) {
    target = def;
    return add({makeSpec(name, ParamType::File, std::move(def)),
                [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<std::string>(v); }});
}

ParamBuilder ParameterSet::intList(const std::string& name, IntList& target, IntList def) {
    target = def;
    return add({makeSpec(name, ParamType::IntList, std::move(def)),
                [&target] { return ParamValue(target); },
                [&target](const ParamValue& v) { target = std::get<IntList>(v); }});
}

ParamBuilder ParameterSet::declareEnum(const std::string& name, std::vector<std::string> choices,
                                       int def, std::function<int()> get,
                                       std::function<void(int)> set) {
    if (def < 0 || def >= static_cast<int>(choices.size()))
        throw std::logic_error("enum parameter '" + name + "' has a default outside its choices");
    ParamSpec spec = makeSpec(name, ParamType::Enum, choices[def]);
    spec.choices = choices;
    set(def);
    auto names = std::make_shared<std::vector<std::string>>(std::move(choices));
    return add({std::move(spec), [names, get] { return ParamValue((*names)[get()]); },
                [names, set](const ParamValue& v) {
                    const auto& chosen = std::get<std::string>(v);
                    for (std::size_t c = 0; c < names->size(); ++c)
                        if ((*names)[c] == chosen) set(static_cast<int>(c));
                }});
}

ParamBuilder ParameterSet::custom(ParamSpec spec, std::function<ParamValue()> get,
                                  std::function<void(const ParamValue&)> set) {
    return add({std::move(spec), std::move(get), std::move(set)});
}

const Parameter* ParameterSet::find(const std::string& name) const {
    for (const Parameter& p : params_)
        if (p.spec.name == name) return &p;
    return nullptr;
}

std::vector<std::string> ParameterSet::names() const {
    std::vector<std::string> result;
    for (const Parameter& p : params_) result.push_back(p.spec.name);
    return result;
}

const Parameter& ParameterSet::require(const std::string& name) const {
    if (const Parameter* p = find(name)) return *p;
    std::string detail = "no parameter '" + name + "'";
    if (params_.empty()) {
        detail += " (it has no parameters)";
    } else {
        detail += "; its parameters are";
        for (std::size_t k = 0; k < params_.size(); ++k)
            detail += (k ? ", " : " ") + params_[k].spec.name;
    }
    // The parameter does not exist: the error concerns the component alone.
    throw ParameterError(owner_, "", detail);
}

ParamValue ParameterSet::get(const std::string& name) const { return require(name).get(); }

const ParameterSet::OldSpelling* ParameterSet::findOldSpelling(const std::string& name,
                                                               const ParamValue& value) const {
    const auto* text = std::get_if<std::string>(&value);
    if (!text) return nullptr;
    for (const OldSpelling& o : oldSpellings_)
        if (o.parameter == name && o.old == *text) return &o;
    return nullptr;
}

void ParameterSet::noteSpelling(const std::string& name, const OldSpelling* used) {
    std::erase_if(used_, [&name](const OldSpelling& o) { return o.parameter == name; });
    if (used) used_.push_back(*used);
}

void ParameterSet::set(const std::string& name, const ParamValue& value) {
    const Parameter& p = require(name);
    const OldSpelling* old = findOldSpelling(name, value);
    p.set(checkValue(p.spec, old ? ParamValue(old->choice) : value, owner_));
    noteSpelling(name, old);
    ++revision_;
}

void ParameterSet::setFromString(const std::string& name, const std::string& text) {
    const Parameter& p = require(name);
    if (p.spec.type == ParamType::Enum) {
        // parseValue would refuse an old spelling: an enum's text is the choice's name, which
        // set() checks, blanks around it trimmed as parseValue trims them.
        const auto first = text.find_first_not_of(" \t");
        const auto last = text.find_last_not_of(" \t");
        const std::string choice =
            first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
        set(name, choice);
        return;
    }
    p.set(parseValue(p.spec, text, owner_));
    ++revision_;
}

void ParameterSet::resetToDefaults() {
    for (const Parameter& p : params_) p.set(p.spec.defaultValue);
    used_.clear();
    ++revision_;
}

std::vector<ParameterSet::Note> ParameterSet::notes() const {
    std::vector<Note> result;
    for (const OldSpelling& o : used_)
        result.push_back({o.parameter, (owner_.empty() ? o.parameter : owner_ + "." + o.parameter) +
                                           ": '" + o.old + "' is the old name of '" + o.choice +
                                           "'; it loads as '" + o.choice +
                                           "', and saving writes '" + o.choice + "'"});
    return result;
}

double ParameterSet::getReal(const std::string& name) const { return std::get<double>(get(name)); }
std::int64_t ParameterSet::getInt(const std::string& name) const {
    return std::get<std::int64_t>(get(name));
}
bool ParameterSet::getBool(const std::string& name) const { return std::get<bool>(get(name)); }
Vec3d ParameterSet::getVec3(const std::string& name) const { return std::get<Vec3d>(get(name)); }
std::string ParameterSet::getString(const std::string& name) const {
    return std::get<std::string>(get(name));
}
IntList ParameterSet::getIntList(const std::string& name) const {
    return std::get<IntList>(get(name));
}

}  // namespace weft
