#pragma once
// 32-bit values appended to a byte string in a chosen byte order, for the point caches: PC2
// is little-endian, MDD big-endian, whatever the machine writing them.

#include <cstdint>
#include <cstring>
#include <string>

namespace weft {

enum class ByteOrder { Little, Big };

inline void appendUint32(std::string& out, std::uint32_t value, ByteOrder order) {
    char bytes[4];
    for (int k = 0; k < 4; ++k) {
        const int shift = order == ByteOrder::Little ? 8 * k : 8 * (3 - k);
        bytes[k] = static_cast<char>((value >> shift) & 0xffu);
    }
    out.append(bytes, 4);
}

inline void appendInt32(std::string& out, std::int32_t value, ByteOrder order) {
    appendUint32(out, static_cast<std::uint32_t>(value), order);
}

inline void appendFloat(std::string& out, float value, ByteOrder order) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    appendUint32(out, bits, order);
}

}  // namespace weft
