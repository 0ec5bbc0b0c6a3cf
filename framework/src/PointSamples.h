#pragma once
// The particles' positions of every frame, as the float triples of a point cache (PC2, MDD)
// in its byte order: what both caches write after their headers.

#include "BinaryOut.h"

#include <weft/Cloth.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

namespace weft {

class PointSamples {
public:
    explicit PointSamples(ByteOrder order) : order_(order) {}

    // The first frame fixes the point count.
    void add(const Cloth& cloth) {
        if (frames_ == 0) points_ = cloth.particleCount();
        for (std::size_t p = 0; p < points_; ++p)
            for (int a = 0; a < 3; ++a) appendFloat(bytes_, cloth.x[p][a], order_);
        ++frames_;
    }

    // The point count as a header stores it; throws when 32 bits do not hold it.
    std::int32_t pointCount(const std::filesystem::path& file, const char* format) const {
        if (points_ > std::size_t(std::numeric_limits<std::int32_t>::max()))
            throw std::runtime_error("cannot write '" + file.string() + "': too many points for " +
                                     format);
        return std::int32_t(points_);
    }
    int frames() const { return frames_; }
    const std::string& bytes() const { return bytes_; }

private:
    ByteOrder order_;
    std::size_t points_ = 0;
    int frames_ = 0;
    std::string bytes_;
};

}  // namespace weft
