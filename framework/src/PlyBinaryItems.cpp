#include "PlyBinaryItems.h"

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <bit>
#include <cstring>

namespace weft {

namespace {

template <class T>
T decoded(const unsigned char* b) {
    T value;
    std::memcpy(&value, b, sizeof value);
    return value;
}

}  // namespace

PlyBinaryItems::PlyBinaryItems(std::string_view bytes, std::size_t dataStart, bool bigEndian,
                               const std::string& fileName)
    : bytes_(bytes),
      fileName_(fileName),
      at_(dataStart),
      swap_(bigEndian != (std::endian::native == std::endian::big)) {}

void PlyBinaryItems::fail(const std::string& what) const {
    throw BuildError("cloth.mesh", "mesh file '" + fileName_ + "': " + what);
}

std::string PlyBinaryItems::where() const {
    return shownWord(element_->name) + " " + std::to_string(item_) + " (at byte " +
           std::to_string(itemStart_) + ")";
}

std::uint64_t PlyBinaryItems::leastBytesPerItem(const PlyElement& e) const {
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : e.properties)
        bytes += plyTypeSize(p.isList() ? *p.countType : p.type);
    return bytes;
}

void PlyBinaryItems::begin(const PlyElement& element, std::uint64_t item) {
    element_ = &element;
    item_ = item;
    itemStart_ = at_;
}

double PlyBinaryItems::value(const PlyProperty& p, PlyType type) {
    const std::size_t size = plyTypeSize(type);
    if (bytesLeft() < size)
        fail("the data ends in " + shownWord(element_->name) + " " + std::to_string(item_) +
             " of the " + std::to_string(element_->count) + " that the PLY header declares (" +
             where() + ", reading '" + shownWord(p.name) + "')");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + at_, size);
    at_ += size;
    if (swap_) std::reverse(b, b + size);
    switch (type) {
    case PlyType::Int8: return decoded<std::int8_t>(b);
    case PlyType::UInt8: return decoded<std::uint8_t>(b);
    case PlyType::Int16: return decoded<std::int16_t>(b);
    case PlyType::UInt16: return decoded<std::uint16_t>(b);
    case PlyType::Int32: return decoded<std::int32_t>(b);
    case PlyType::UInt32: return decoded<std::uint32_t>(b);
    case PlyType::Float32: return decoded<float>(b);
    case PlyType::Float64: return decoded<double>(b);
    }
    return 0;
}

std::uint64_t PlyBinaryItems::listCount(const PlyProperty& p) {
    const double count = value(p, *p.countType);
    if (count < 0)
        fail(where() + ": the count of its list '" + shownWord(p.name) + "' is negative (" +
             std::to_string(std::int64_t(count)) + ")");
    const std::size_t size = plyTypeSize(p.type);
    if (count > double(bytesLeft() / size))
        fail(where() + ": its list '" + shownWord(p.name) + "' announces " +
             std::to_string(std::uint64_t(count)) + " values of " + std::to_string(size) +
             " bytes, and " + std::to_string(bytesLeft()) + " bytes of data are left");
    return std::uint64_t(count);
}

}  // namespace weft
