#pragma once
// A small argument reader for the subcommands: options with values, repeatable options,
// flags and positionals, with messages that name the option.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace weft::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Arguments {
public:
    // valued: options that take a value ("--steps"); flags: options without one ("--quiet").
    Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
              const std::set<std::string>& flags);

    bool has(const std::string& option) const;
    std::optional<std::string> value(const std::string& option) const;  // the last one given
    std::vector<std::string> values(const std::string& option) const;   // all, in order
    const std::vector<std::string>& positionals() const { return positionals_; }

    // Numeric values with range checks; throw UsageError naming the option.
    std::optional<long long> integer(const std::string& option, long long min, long long max) const;
    std::optional<double> real(const std::string& option, double min, double max) const;

private:
    std::map<std::string, std::vector<std::string>> options_;
    std::set<std::string> flags_;
    std::vector<std::string> positionals_;
};

}  // namespace weft::cli
