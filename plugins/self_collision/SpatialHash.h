#pragma once
// A uniform grid over axis-aligned boxes: the broad phase's index of triangles or edges.
//
// Each box is entered once, in the cell that holds its lower corner, with a copy of the box
// beside it so that a query reads the cell's entries in one sweep of memory. Cells are as
// large as the boxes (all but a few outsized ones, which are kept aside and tested by every
// query), so a box overlapping a query box has its lower corner at most one cell below the
// query's lower corner: a query reads the cells from there to its upper corner, a row of
// cells along z at a time (their entries are contiguous), skipping the rows whose union of
// boxes it misses. Entries sit in box order within a
// cell, so the reports come in the same order for every run.

#include <weft/Types.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace weft::self_collision {

struct Box {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

// Without early exits: the outcome of each comparison is hard to predict, and six compares
// cost less than one mispredicted branch.
inline bool overlaps(const Box& a, const Box& b) {
    return (a.lo.x() <= b.hi.x()) & (b.lo.x() <= a.hi.x()) & (a.lo.y() <= b.hi.y()) &
           (b.lo.y() <= a.hi.y()) & (a.lo.z() <= b.hi.z()) & (b.lo.z() <= a.hi.z());
}

class SpatialHash {
public:
    // Indexes the boxes, in cells as wide as the widest of them (but not wider than twice
    // their mean width, and wider if the boxes' extent would need too many cells).
    void build(const std::vector<Box>& boxes);

    // Calls visit(index) once for every indexed box from `after` + 1 on that overlaps `box`.
    template <class Visit>
    void forEachOverlap(const Box& box, Visit&& visit, std::int32_t after = -1) const {
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(cellOf(box.lo[a], a) - 1, 0);
            hi[a] = std::min(cellOf(box.hi[a], a), dims_[a] - 1);
            if (lo[a] > hi[a]) lo[a] = 1, hi[a] = 0;  // nothing on this axis
        }
        for (int i = lo[0]; i <= hi[0]; ++i)
            for (int j = lo[1]; j <= hi[1]; ++j) {
                const std::size_t row = std::size_t(i) * dims_[1] + j;
                const std::size_t first = row * dims_[2];
                const std::uint32_t end = start_[first + hi[2] + 1];
                std::uint32_t e = start_[first + lo[2]];
                if (e == end || !overlaps(box, rowBox_[row])) continue;
                for (; e < end; ++e)
                    if (entries_[e].index > after && overlaps(box, entries_[e].box))
                        visit(entries_[e].index);
            }
        for (const Entry& entry : outsized_)
            if (entry.index > after && overlaps(box, entry.box)) visit(entry.index);
    }

private:
    struct Entry {
        Box box;
        std::int32_t index = 0;
    };

    // The cell coordinate of v along axis a: may lie outside [0, dims), and a NaN gives a
    // coordinate no query reads.
    int cellOf(float v, int a) const {
        const float c = (v - origin_[a]) * inverse_;
        return c >= 0 ? (c < float(dims_[a]) ? int(c) : dims_[a]) : -2;
    }

    Vec3 origin_ = Vec3::Zero();
    float inverse_ = 1;
    int dims_[3] = {0, 0, 0};
    std::vector<std::uint32_t> start_;  // first entry of each cell, and one past the last
    std::vector<Box> rowBox_;           // the union of the boxes of each row of cells along z
    std::vector<Entry> entries_;
    std::vector<Entry> outsized_;
    std::vector<std::uint32_t> cellOfBox_;  // the build's scratch
};

}  // namespace weft::self_collision
