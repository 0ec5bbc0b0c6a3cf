#pragma once
// The items of an ASCII PLY file's data, one line each (blank lines skipped), read value by
// value for PlyReader. A value is the whole word or nothing (std::from_chars, in its type's
// range: `1.5` is no uchar, `300` no uchar either, `12x` no number), a list holds no more
// values than its line has left, and a line holds no more values than its element's
// properties take. Messages name the line and the item.

#include "PlyHeader.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace weft {

class PlyAsciiItems {
public:
    // `linesBefore`: the header's lines, so that line numbers are the file's.
    PlyAsciiItems(std::string_view bytes, std::size_t dataStart, int linesBefore,
                  const std::string& fileName);

    std::uint64_t bytesLeft() const { return bytes_.size() - at_; }
    // A value takes at least a character and the space or line end after it (the last line
    // may lack its line end: one byte fewer).
    std::uint64_t leastBytesPerItem(const PlyElement& e) const { return 2 * e.properties.size(); }
    std::uint64_t itemsThatFit(std::uint64_t leastBytes) const {
        return (bytesLeft() + 1) / leastBytes;
    }

    // The item's line: the next line that is not blank.
    void begin(const PlyElement& element, std::uint64_t item);
    // The next value of the line as `type`: a scalar property's, or an entry of its list.
    double value(const PlyProperty& p, PlyType type);
    // A list's count, at most the values left on the line.
    std::uint64_t listCount(const PlyProperty& p);
    // Refuses values left on the line.
    void end() const;

    // "line 12, vertex 3"
    std::string where() const;

private:
    [[noreturn]] void fail(const std::string& what) const;
    double parse(std::string_view word, PlyType type, const std::string& what) const;

    std::string_view bytes_;
    const std::string& fileName_;
    std::size_t at_;
    int line_;
    const PlyElement* element_ = nullptr;
    std::uint64_t item_ = 0;
    std::vector<std::string_view> words_;  // the item's line
    std::size_t next_ = 0;                 // its next word
};

}  // namespace weft
