#include "SweepPlan.h"

#include <weft/ClothParameters.h>
#include <weft/NumberText.h>

#include <cmath>
#include <cstdio>

namespace weft::cli {

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a seed gives the same stream on every machine,
// which the standard library's distributions do not promise.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    // As if next() had been called n times: the state only counts the calls.
    void skip(std::uint64_t n) { state_ += n * 0x9e3779b97f4a7c15ULL; }
    // Uniform in [0, 1), from the top 53 bits: exact arithmetic, the same bits everywhere.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t state_;
};

// A point of a log range, t in [0, 1]. exp and log come from the C library, whose last bit
// may differ between machines; rounded to 12 significant digits the value does not (and
// 1e3..1e5 gives 10000, not 9999.999999999995).
double logPoint(double from, double to, double t) {
    const double raw = std::exp(std::log(from) + (std::log(to) - std::log(from)) * t);
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", raw);
    return std::strtod(text, nullptr);
}

double linearPoint(double from, double to, double t) { return from + (to - from) * t; }

ParamValue numberFor(const ParamSpec& spec, double value) {
    if (spec.type == ParamType::Int) return std::int64_t(std::llround(value));
    return value;
}

Diagnostic at(const SweepFile& file, SweepPlace place, const std::string& message) {
    return {file.file.string(), place.line, place.column, message};
}

}  // namespace

std::string valueText(const ParamValue& value) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const { return shortestNumberText(d); }
        std::string operator()(const Vec3d& v) const {
            return shortestNumberText(v.x()) + "," + shortestNumberText(v.y()) + "," + shortestNumberText(v.z());
        }
        std::string operator()(const std::string& s) const { return s; }
        std::string operator()(const IntList& list) const {
            std::string text;
            for (std::size_t k = 0; k < list.size(); ++k)
                text += (k ? "," : "") + std::to_string(list[k]);
            return text;
        }
    };
    return std::visit(Visitor{}, value);
}

const ParamSpec* findParameter(const Scene& scene, const std::string& parameter,
                               std::string* message) {
    static const ParamSpec enabled = [] {
        ParamSpec spec;
        spec.name = "enabled";
        spec.type = ParamType::Bool;
        spec.defaultValue = true;
        return spec;
    }();
    const auto dot = parameter.find('.');
    const std::string name = parameter.substr(0, dot);
    const std::string param = parameter.substr(dot + 1);
    const Component* component = scene.find(name);
    if (!component && name == kClothName) {
        if (const ParamSpec* field = findClothField(param)) return field;
        std::string names;
        for (const ParamSpec& spec : clothFieldSpecs())
            names += (names.empty() ? "" : ", ") + spec.name;
        *message = parameter + ": the cloth has no field '" + param + "'; its fields: " + names;
        return nullptr;
    }
    if (!component) {
        std::string names;
        for (const Component* c : scene.components())
            names += (names.empty() ? "" : ", ") + c->name();
        *message = parameter + ": the scene has no component named '" + name + "'; it has " + names;
        return nullptr;
    }
    if (const Parameter* found = component->params().find(param)) return &found->spec;
    if (param == "enabled") return &enabled;
    std::string names;
    for (const std::string& n : component->params().names())
        names += (names.empty() ? "" : ", ") + n;
    *message =
        parameter + ": " + name + " has no parameter '" + param + "'; its parameters: " + names;
    return nullptr;
}

void applyAssignment(Scene& scene, const SweepAssignment& assignment) {
    const auto dot = assignment.parameter.find('.');
    Component* component = scene.find(assignment.parameter.substr(0, dot));
    const std::string param = assignment.parameter.substr(dot + 1);
    if (!component) {  // findParameter accepted it: a field of the cloth
        setClothField(scene.cloth, param, assignment.value);
        return;
    }
    if (!component->params().contains(param) && param == "enabled") {
        component->setEnabled(std::get<bool>(assignment.value));
        return;
    }
    component->params().set(param, assignment.value);
}

std::string runFolderName(long long index, long long runCount) {
    int width = 5;
    for (long long n = runCount - 1; n >= 100000; n /= 10) ++width;
    char name[48];
    std::snprintf(name, sizeof name, "run_%0*lld", width, index);
    return name;
}

SweepPlan planSweep(SweepFile file, const Scene& scene, bool force) {
    SweepPlan plan;
    std::vector<Diagnostic> problems;
    // A value as the parameter takes it, or a problem at its place.
    auto typed = [&](const ParamSpec& spec, const std::string& parameter,
                     const SweepValueText& text) -> std::optional<ParamValue> {
        const std::string owner = parameter.substr(0, parameter.find('.'));
        try {
            return checkValue(spec, parseValue(spec, text.text, owner), owner);
        } catch (const ParameterError& e) {
            problems.push_back(at(file, text.place, e.what()));
            return std::nullopt;
        }
    };
    auto checkedNumber = [&](const ParamSpec& spec, const std::string& parameter, double value,
                             SweepPlace place) {
        const std::string owner = parameter.substr(0, parameter.find('.'));
        try {
            checkValue(spec, numberFor(spec, value), owner);
        } catch (const ParameterError& e) {
            problems.push_back(at(file, place, e.what()));
        }
    };

    for (std::size_t k = 0; k < file.vary.size(); ++k) {
        const SweepAxis& source = file.vary[k];
        std::string message;
        const ParamSpec* spec = findParameter(scene, source.parameter, &message);
        if (!spec) {
            problems.push_back(at(file, source.place, message));
            continue;
        }
        SweepPlan::Axis axis;
        axis.parameter = source.parameter;
        axis.spec = *spec;
        axis.source = k;
        if (source.kind == SweepAxis::Kind::List) {
            for (const SweepValueText& text : source.values)
                if (auto value = typed(*spec, source.parameter, text))
                    axis.values.push_back(*value);
        } else if (spec->type != ParamType::Real && spec->type != ParamType::Int) {
            problems.push_back(at(file, source.rangePlace,
                                  source.parameter + ": a range needs a real or int parameter; " +
                                      "this one is " + paramTypeName(spec->type) +
                                      ": list its values"));
            continue;
        } else {
            // Every point lies between the ends, so the ends alone tell whether all fit.
            checkedNumber(*spec, source.parameter, source.from, source.rangePlace);
            checkedNumber(*spec, source.parameter, source.to, source.rangePlace);
            for (long long n = 0; n < source.count && !file.randomRuns; ++n) {
                const double t = source.count == 1 ? 0.0 : double(n) / double(source.count - 1);
                const double point = n == source.count - 1 && source.count > 1 ? source.to
                                     : n == 0                                  ? source.from
                                     : source.log ? logPoint(source.from, source.to, t)
                                                  : linearPoint(source.from, source.to, t);
                axis.values.push_back(numberFor(*spec, point));
                if (axis.values.size() > std::size_t(kMaxRunsWithoutForce) && !force) break;
            }
        }
        plan.axes.push_back(std::move(axis));
    }
    for (const SweepCombination& combination : file.combinations) {
        std::vector<SweepAssignment> assignments;
        for (std::size_t k = 0; k < combination.values.size(); ++k) {
            const auto& [parameter, text] = combination.values[k];
            std::string message;
            const ParamSpec* spec = findParameter(scene, parameter, &message);
            if (!spec) {
                problems.push_back(at(file, combination.keyPlaces[k], message));
                continue;
            }
            if (auto value = typed(*spec, parameter, text))
                assignments.push_back({parameter, *value, spec->type});
        }
        plan.combinations.push_back(std::move(assignments));
    }
    if (!problems.empty()) throw SweepError(problems);

    // The count in floating point first: a product of counts can overflow a long long.
    double count = double(std::max<std::size_t>(1, plan.combinations.size()));
    if (file.randomRuns) {
        count *= double(*file.randomRuns);
    } else {
        for (const SweepPlan::Axis& axis : plan.axes) count *= double(axis.values.size());
    }
    if (count > double(kMaxRunsWithoutForce) && !force) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "the sweep has %.6g runs, more than %lld: give --force to run them all",
                      count, kMaxRunsWithoutForce);
        const SweepPlace place =
            file.randomRuns || file.vary.empty() ? file.samplePlace : file.vary.front().place;
        throw SweepError({at(file, place, text)});
    }
    plan.runCount = static_cast<long long>(count);
    plan.file = std::move(file);
    return plan;
}

SweepRun SweepPlan::run(long long index) const {
    SweepRun run;
    run.index = index;
    const long long combinationCount = std::max<long long>(1, (long long)combinations.size());
    const long long perCombination = runCount / combinationCount;
    const long long combination = index / perCombination;
    long long within = index % perCombination;
    if (!combinations.empty()) run.assignments = combinations[std::size_t(combination)];

    if (file.randomRuns) {
        // Sample `within` is the same in every combination: the combinations are compared on
        // the same draws. Each sample takes one draw per axis, in file order.
        SplitMix64 random(file.seed);
        random.skip(std::uint64_t(within) * axes.size());
        for (const Axis& axis : axes) {
            const SweepAxis& source = file.vary[axis.source];
            const double u = random.uniform();
            ParamValue value;
            if (source.kind == SweepAxis::Kind::List) {
                value = axis.values[std::min(axis.values.size() - 1,
                                             std::size_t(u * double(axis.values.size())))];
            } else if (axis.spec.type == ParamType::Int) {
                // Every integer of [from, to] equally likely.
                const double low = std::ceil(std::min(source.from, source.to));
                const double high = std::floor(std::max(source.from, source.to));
                value = source.log
                            ? std::int64_t(std::llround(logPoint(source.from, source.to, u)))
                            : std::int64_t(std::min(high, low + std::floor(u * (high - low + 1))));
            } else {
                value = source.log ? logPoint(source.from, source.to, u)
                                   : linearPoint(source.from, source.to, u);
            }
            run.assignments.push_back({axis.parameter, value, axis.spec.type});
        }
        return run;
    }
    // The grid: the last axis varies fastest, as nested loops written in the file's order.
    std::vector<std::size_t> digits(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
        const long long size = (long long)axes[k].values.size();
        digits[k] = std::size_t(within % size);
        within /= size;
    }
    for (std::size_t k = 0; k < axes.size(); ++k)
        run.assignments.push_back({axes[k].parameter, axes[k].values[digits[k]],
                                   axes[k].spec.type});
    return run;
}

}  // namespace weft::cli
