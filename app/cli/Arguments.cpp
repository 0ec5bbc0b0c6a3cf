#include "Arguments.h"

#include <charconv>
#include <cmath>

namespace weft::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
    for (std::size_t k = 0; k < args.size(); ++k) {
        std::string arg = args[k];
        if (arg.rfind("--", 0) != 0 || arg == "--") {
            positionals_.push_back(arg);
            continue;
        }
        std::optional<std::string> inlineValue;
        if (const auto equals = arg.find('='); equals != std::string::npos) {
            inlineValue = arg.substr(equals + 1);
            arg = arg.substr(0, equals);
        }
        if (valued.count(arg)) {
            if (!inlineValue && k + 1 >= args.size()) throw UsageError(arg + " needs a value");
            options_[arg].push_back(inlineValue ? *inlineValue : args[++k]);
        } else if (flags.count(arg)) {
            if (inlineValue) throw UsageError(arg + " takes no value");
            flags_.insert(arg);
        } else {
            std::string known;
            for (const auto& o : valued) known += " " + o;
            for (const auto& o : flags) known += " " + o;
            throw UsageError("unknown option " + arg + "; options here:" + known);
        }
    }
}

bool Arguments::has(const std::string& option) const {
    return flags_.count(option) || options_.count(option);
}

std::optional<std::string> Arguments::value(const std::string& option) const {
    const auto found = options_.find(option);
    if (found == options_.end()) return std::nullopt;
    return found->second.back();
}

std::vector<std::string> Arguments::values(const std::string& option) const {
    const auto found = options_.find(option);
    return found == options_.end() ? std::vector<std::string>{} : found->second;
}

std::optional<long long> Arguments::integer(const std::string& option, long long min,
                                            long long max) const {
    const auto text = value(option);
    if (!text) return std::nullopt;
    long long n = 0;
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), n);
    if (error != std::errc() || end != text->data() + text->size())
        throw UsageError(option + " expects an integer, got '" + *text + "'");
    if (n < min || n > max)
        throw UsageError(option + " must be between " + std::to_string(min) + " and " +
                         std::to_string(max) + ", got " + *text);
    return n;
}

std::optional<double> Arguments::real(const std::string& option, double min, double max) const {
    const auto text = value(option);
    if (!text) return std::nullopt;
    double d = 0;
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), d);
    if (error != std::errc() || end != text->data() + text->size() || !std::isfinite(d))
        throw UsageError(option + " expects a number, got '" + *text + "'");
    if (d < min || d > max)
        throw UsageError(option + " must be between " + std::to_string(min) + " and " +
                         std::to_string(max) + ", got " + *text);
    return d;
}

}  // namespace weft::cli
