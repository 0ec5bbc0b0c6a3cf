#pragma once
// A word for a POSIX shell: as it is when it holds only characters no shell reads specially,
// otherwise in single quotes (a quote inside as '\'').

#include <string>

namespace weft::cli {

inline std::string shellQuote(const std::string& word) {
    const bool plain = !word.empty() &&
                       word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+./=,:@%") == std::string::npos;
    if (plain) return word;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

}  // namespace weft::cli
