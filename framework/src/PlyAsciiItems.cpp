#include "PlyAsciiItems.h"

#include "MeshFileWords.h"

#include <weft/ClothBuilder.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace weft {

namespace {

struct IntegerRange {
    std::int64_t low, high;
};

IntegerRange rangeOf(PlyType type) {
    switch (type) {
    case PlyType::Int8: return {-128, 127};
    case PlyType::UInt8: return {0, 255};
    case PlyType::Int16: return {-32768, 32767};
    case PlyType::UInt16: return {0, 65535};
    case PlyType::Int32: return {std::numeric_limits<std::int32_t>::min(), 2147483647};
    case PlyType::UInt32: return {0, 4294967295};
    default: return {0, 0};
    }
}

}  // namespace

PlyAsciiItems::PlyAsciiItems(std::string_view bytes, std::size_t dataStart, int linesBefore,
                             const std::string& fileName)
    : bytes_(bytes), fileName_(fileName), at_(dataStart), line_(linesBefore) {}

void PlyAsciiItems::fail(const std::string& what) const {
    throw BuildError("cloth.mesh", "mesh file '" + fileName_ + "': " + what);
}

std::string PlyAsciiItems::where() const {
    return "line " + std::to_string(line_) + ", " + shownWord(element_->name) + " " +
           std::to_string(item_);
}

void PlyAsciiItems::begin(const PlyElement& element, std::uint64_t item) {
    element_ = &element;
    item_ = item;
    words_.clear();
    next_ = 0;
    while (words_.empty()) {
        if (at_ >= bytes_.size())
            fail("the data ends in " + shownWord(element.name) + " " + std::to_string(item) +
                 " of the " + std::to_string(element.count) +
                 " that the PLY header declares (after line " + std::to_string(line_) + ")");
        // A line ends at \n, \r\n or \r.
        std::size_t end = bytes_.find_first_of("\r\n", at_);
        if (end == std::string_view::npos) end = bytes_.size();
        const std::string_view line = bytes_.substr(at_, end - at_);
        at_ = end + 1;
        if (end < bytes_.size() && bytes_[end] == '\r' && at_ < bytes_.size() &&
            bytes_[at_] == '\n')
            ++at_;
        ++line_;
        std::size_t k = 0;
        auto separator = [](char c) { return c == ' ' || c == '\t'; };
        while (k < line.size()) {
            while (k < line.size() && separator(line[k])) ++k;
            const std::size_t start = k;
            while (k < line.size() && !separator(line[k])) ++k;
            if (k > start) words_.push_back(line.substr(start, k - start));
        }
    }
}

double PlyAsciiItems::parse(std::string_view word, PlyType type, const std::string& what) const {
    double value = 0;
    if (!plyTypeIsInteger(type)) {
        const bool read = type == PlyType::Float32 ? parseReal<float>(withoutPlus(word), value)
                                                   : parseReal<double>(withoutPlus(word), value);
        if (!read)
            fail(where() + ": '" + shownWord(word) + "' is not of type " + plyTypeName(type) +
                 " (a number in its range), for " + what);
        return value;
    }
    const IntegerRange range = rangeOf(type);
    const std::string_view digits = withoutPlus(word);
    std::int64_t integer = 0;
    const char* end = digits.data() + digits.size();
    const auto read = std::from_chars(digits.data(), end, integer);
    if (read.ptr != end || read.ec != std::errc() || integer < range.low || integer > range.high)
        fail(where() + ": '" + shownWord(word) + "' is not of type " + plyTypeName(type) +
             " (an integer from " + std::to_string(range.low) + " to " +
             std::to_string(range.high) + "), for " + what);
    return double(integer);
}

double PlyAsciiItems::value(const PlyProperty& p, PlyType type) {
    if (next_ >= words_.size())
        fail(where() + ": the line ends before the value of '" + shownWord(p.name) + "'");
    return parse(words_[next_++], type,
                 p.isList() ? "its list '" + shownWord(p.name) + "'"
                            : "'" + shownWord(p.name) + "'");
}

std::uint64_t PlyAsciiItems::listCount(const PlyProperty& p) {
    const std::string list = "its list '" + shownWord(p.name) + "'";
    if (next_ >= words_.size()) fail(where() + ": the line ends before the count of " + list);
    const std::string_view word = words_[next_++];
    const double count = parse(word, *p.countType, "the count of " + list);
    if (count < 0)
        fail(where() + ": the count of " + list + " is negative (" + shownWord(word) + ")");
    const std::size_t left = words_.size() - next_;
    if (count > double(left))
        fail(where() + " announces a list of " + shownWord(word) + " values and then gives " +
             std::to_string(left) + " on its line");
    return std::uint64_t(count);
}

void PlyAsciiItems::end() const {
    if (next_ == words_.size()) return;
    std::string properties;
    for (const PlyProperty& p : element_->properties)
        properties += (properties.empty() ? "" : ", ") + shownWord(p.name);
    fail(where() + ": the line has " + std::to_string(words_.size() - next_) +
         " value(s) more than the element's properties take (" + properties +
         "); a line holds one " + shownWord(element_->name));
}

}  // namespace weft
