#include "SpatialHash.h"

#include <cmath>
#include <limits>

namespace weft::self_collision {

namespace {

// Boxes wider than this share of a cell are kept aside: a little under 1, so that rounding in
// cellOf() cannot put an overlapping box two cells below a query.
constexpr float kFitting = 0.99f;
// At most this many cells per box (and a floor for tiny inputs): a cloth spread far apart
// gets larger cells rather than a huge table.
constexpr std::size_t kCellsPerBox = 8;
constexpr std::size_t kFewestCells = 4096;
// Cells are at most this many times the mean width of a box.
constexpr float kWidestOverMean = 2;

}  // namespace

void SpatialHash::build(const std::vector<Box>& boxes) {
    const std::size_t n = boxes.size();
    Vec3 lo = Vec3::Constant(std::numeric_limits<float>::max()), hi = -lo;
    double sum = 0;
    float largest = 0;
    for (const Box& b : boxes) {
        lo = lo.cwiseMin(b.lo);
        hi = hi.cwiseMax(b.lo);
        const float extent = (b.hi - b.lo).maxCoeff();
        if (extent > 0) {  // false for a NaN too
            sum += extent;
            largest = std::max(largest, extent);
        }
    }
    // As wide as the widest box, unless a few stretched ones are far wider than the rest.
    const float mean = n > 0 ? float(sum / double(n)) : 0;
    const float cellSize = std::min(largest, kWidestOverMean * mean) / kFitting;
    if (n == 0 || !lo.allFinite() || !hi.allFinite()) lo = hi = Vec3::Zero();
    origin_ = lo;
    float cell = cellSize > 0 ? cellSize : 1;  // false for a NaN too
    const std::size_t limit = std::max(kCellsPerBox * n, kFewestCells);
    for (;;) {
        std::size_t total = 1;
        for (int a = 0; a < 3; ++a) {
            dims_[a] = int(std::min((hi[a] - lo[a]) / cell, 1e6f)) + 1;
            total *= std::size_t(dims_[a]);
        }
        if (total <= limit) break;
        cell *= 1.5f;
    }
    inverse_ = 1 / cell;

    const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
    start_.assign(cells + 1, 0);
    cellOfBox_.resize(n);
    outsized_.clear();
    constexpr std::uint32_t kOutsized = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t b = 0; b < n; ++b) {
        const Box& box = boxes[b];
        const int i = cellOf(box.lo.x(), 0), j = cellOf(box.lo.y(), 1), k = cellOf(box.lo.z(), 2);
        const bool fits = (box.hi - box.lo).maxCoeff() <= kFitting * cell && i >= 0 &&
                          i < dims_[0] && j >= 0 && j < dims_[1] && k >= 0 && k < dims_[2];
        if (!fits) {
            cellOfBox_[b] = kOutsized;
            outsized_.push_back({box, std::int32_t(b)});
            continue;
        }
        const std::uint32_t id = std::uint32_t((std::size_t(i) * dims_[1] + j) * dims_[2] + k);
        cellOfBox_[b] = id;
        ++start_[id + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    entries_.resize(start_[cells]);
    // Counting sort by cell, stable in box order; start_ is shifted by one cell while it
    // serves as the next free slot, then back.
    for (std::size_t b = 0; b < n; ++b) {
        const std::uint32_t id = cellOfBox_[b];
        if (id != kOutsized) entries_[start_[id]++] = {boxes[b], std::int32_t(b)};
    }
    for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
    const std::size_t rows = std::size_t(dims_[0]) * dims_[1];
    rowBox_.resize(rows);
    for (std::size_t r = 0; r < rows; ++r) {
        const std::uint32_t begin = start_[r * dims_[2]], end = start_[(r + 1) * dims_[2]];
        if (begin == end) continue;
        Box& u = rowBox_[r];
        u = entries_[begin].box;
        for (std::uint32_t e = begin + 1; e < end; ++e) {
            u.lo = u.lo.cwiseMin(entries_[e].box.lo);
            u.hi = u.hi.cwiseMax(entries_[e].box.hi);
        }
    }
}

}  // namespace weft::self_collision
