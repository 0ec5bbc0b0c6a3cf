// One grammar for the text of values (ValueGrammar.h). The YAML loader hands it a plain
// scalar as the YAML parser read it; `--set` and the editor hand it the user's text, trimmed.

#include "ValueGrammar.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace weft::detail {

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

// A leading '+', which from_chars does not read; a second sign after it is no number.
const char* afterPlus(const std::string& text) {
    const char* begin = text.data();
    if (*begin == '+' && text.size() > 1 && begin[1] != '+' && begin[1] != '-') ++begin;
    return begin;
}

}  // namespace

std::optional<double> readReal(const std::string& text, bool* outOfRange) {
    if (outOfRange) *outOfRange = false;
    const std::string t = lower(text);
    if (t == ".nan" || t == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (t == ".inf" || t == "+.inf" || t == "inf" || t == "+inf")
        return std::numeric_limits<double>::infinity();
    if (t == "-.inf" || t == "-inf") return -std::numeric_limits<double>::infinity();
    if (t.empty() || t.find_first_of("0123456789") == std::string::npos) return std::nullopt;
    // from_chars would also read "infinity", "nan(...)" and hex forms; YAML has none of them.
    if (t.find_first_not_of("0123456789+-.e") != std::string::npos) return std::nullopt;
    const char* end = t.data() + t.size();
    double value = 0;
    const auto result = std::from_chars(afterPlus(t), end, value);
    if (result.ptr != end) return std::nullopt;
    if (result.ec == std::errc::result_out_of_range) {
        if (outOfRange) *outOfRange = true;
        return std::nullopt;
    }
    if (result.ec != std::errc()) return std::nullopt;
    return value;
}

std::optional<std::int64_t> readInteger(const std::string& text) {
    if (text.empty()) return std::nullopt;
    const char* begin = afterPlus(text);
    const char* end = text.data() + text.size();
    std::int64_t value = 0;
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end || begin == end) return std::nullopt;
    return value;
}

std::optional<std::int64_t> readIntegral(const std::string& text) {
    if (const auto value = readInteger(text)) return value;
    const auto real = readReal(text);
    if (real && std::isfinite(*real) && std::floor(*real) == *real && std::abs(*real) < 9.0e15)
        return static_cast<std::int64_t>(*real);
    return std::nullopt;
}

std::optional<bool> readBoolean(const std::string& text) {
    const std::string t = lower(text);
    if (t == "true" || t == "yes" || t == "on") return true;
    if (t == "false" || t == "no" || t == "off") return false;
    return std::nullopt;
}

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

std::vector<std::string> listItems(const std::string& text) {
    std::string t = trimmed(text);
    if (t.size() >= 2 && t.front() == '[' && t.back() == ']') t = t.substr(1, t.size() - 2);
    std::vector<std::string> items;
    std::string item;
    for (char c : t) {
        if (c == ',' || c == ' ' || c == '\t') {
            if (!item.empty()) items.push_back(item);
            item.clear();
        } else {
            item += c;
        }
    }
    if (!item.empty()) items.push_back(item);
    return items;
}

}  // namespace weft::detail
