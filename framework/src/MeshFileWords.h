#pragma once
// The words of a text mesh file (PLY, STL): shown in a message, read as a real number.

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace weft {

// A word as a message shows it: its first 40 characters, each unprintable byte as `?`.
inline std::string shownWord(std::string_view word) {
    std::string out;
    for (const char c : word.substr(0, 40)) out += (c >= ' ' && c <= '~') ? c : '?';
    if (word.size() > 40) out += "...";
    return out;
}

// std::from_chars reads no leading `+`, which some writers put before positive numbers.
inline std::string_view withoutPlus(std::string_view word) {
    if (word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+')
        word.remove_prefix(1);
    return word;
}

// A real of `Real`'s precision; false when the word is not one or lies beyond its range. A
// value too small for it (below the smallest normal float, say) is rounded as any other.
template <class Real>
bool parseReal(std::string_view word, double& out) {
    Real value{};
    const char* end = word.data() + word.size();
    auto read = std::from_chars(word.data(), end, value);
    if (read.ptr != end) return false;
    if (read.ec == std::errc::result_out_of_range) {
        long double wide = 0;
        read = std::from_chars(word.data(), end, wide);
        if (read.ptr != end || read.ec != std::errc() ||
            !(std::fabs(wide) < std::numeric_limits<Real>::min()))
            return false;
        value = static_cast<Real>(wide);
    } else if (read.ec != std::errc()) {
        return false;
    }
    out = double(value);
    return true;
}

}  // namespace weft
