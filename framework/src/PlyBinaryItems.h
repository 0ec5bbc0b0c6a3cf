#pragma once
// The items of a binary PLY file's data (little- or big-endian), read value by value for
// PlyReader: every value within the file, every list's count within what is left of it.
// Messages name the item and the byte it starts at.

#include "PlyHeader.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace weft {

class PlyBinaryItems {
public:
    PlyBinaryItems(std::string_view bytes, std::size_t dataStart, bool bigEndian,
                   const std::string& fileName);

    std::uint64_t bytesLeft() const { return bytes_.size() - at_; }
    // Its scalars, and the counts of its lists (which may be empty).
    std::uint64_t leastBytesPerItem(const PlyElement& e) const;
    std::uint64_t itemsThatFit(std::uint64_t leastBytes) const { return bytesLeft() / leastBytes; }

    void begin(const PlyElement& element, std::uint64_t item);
    // The next value as `type`: a scalar property's, or an entry of its list.
    double value(const PlyProperty& p, PlyType type);
    // A list's count; its entries must fit in what is left of the file.
    std::uint64_t listCount(const PlyProperty& p);
    void end() const {}

    // "vertex 3 (at byte 180)"
    std::string where() const;

private:
    [[noreturn]] void fail(const std::string& what) const;

    std::string_view bytes_;
    const std::string& fileName_;
    std::size_t at_;
    bool swap_;  // the file's byte order is not this machine's
    const PlyElement* element_ = nullptr;
    std::uint64_t item_ = 0;
    std::size_t itemStart_ = 0;
};

}  // namespace weft
