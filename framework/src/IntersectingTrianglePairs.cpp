// The broad phase over a cloth's triangles: a uniform grid of their bounding boxes, so that
// the exact test runs only on pairs whose boxes overlap.
//
// The grid is a sorted list of (cell, triangle) entries rather than a hash table: sorting
// brings each cell's triangles together, costs O(n log n) with a small constant, and makes
// the order of the work, hence of nothing but the work, independent of any hashing. A pair
// whose boxes overlap shares every cell of the overlap; it is tested only in one of them, the
// cell of the overlap's lowest corner. Boxes are closed (touching boxes overlap) because
// touching triangles intersect.
//
// The cell size is the mean largest side of the boxes, so a typical triangle covers a few
// cells. A triangle much larger than the others (a torn or stretched one) would cover very
// many; such triangles stay out of the grid and are tested against every other triangle.

#include <weft/TriangleIntersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace weft {

namespace {

// Triangles covering more cells than this go to the list of large triangles.
constexpr std::int64_t kMaxCellsPerTriangle = 64;

struct Box {
    Vec3 min, max;
};

bool boxesOverlap(const Box& a, const Box& b) {
    return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

bool shareVertex(const std::array<Index, 3>& s, const std::array<Index, 3>& t) {
    for (Index i : s)
        if (i == t[0] || i == t[1] || i == t[2]) return true;
    return false;
}

using Cell = std::array<std::int32_t, 3>;

struct CellEntry {
    Cell cell;
    Index triangle;
    friend bool operator<(const CellEntry& a, const CellEntry& b) {
        return a.cell != b.cell ? a.cell < b.cell : a.triangle < b.triangle;
    }
};

// Cell coordinates of points: monotone in each coordinate (so a box's cells are the range
// between the cells of its corners), clamped to the index range far away from the cloth.
class CellGrid {
public:
    CellGrid(const Vec3& origin, double size) : origin_(origin.cast<double>()), size_(size) {}

    Cell cellOf(const Vec3& p) const {
        Cell cell;
        for (int axis = 0; axis < 3; ++axis) {
            const double k = std::floor((double(p[axis]) - origin_[axis]) / size_);
            cell[axis] = std::int32_t(std::clamp(k, 0.0, double(kMaxCoordinate)));
        }
        return cell;
    }

private:
    static constexpr std::int32_t kMaxCoordinate = std::numeric_limits<std::int32_t>::max() / 2;
    Vec3d origin_;
    double size_;
};

class PairSearch {
public:
    explicit PairSearch(const Cloth& cloth) : cloth_(cloth) {}

    std::vector<TrianglePair> run() {
        const std::vector<Index> candidates = measureBoxes();
        if (candidates.empty()) return {};
        const CellGrid grid(lowestCorner(candidates), meanLargestSide(candidates));
        std::vector<CellEntry> entries;
        std::vector<Index> large;
        entries.reserve(candidates.size() * 4);
        for (Index t : candidates) {
            const Cell low = grid.cellOf(boxes_[t].min), high = grid.cellOf(boxes_[t].max);
            std::int64_t cells = 1;
            for (int axis = 0; axis < 3; ++axis) cells *= std::int64_t(high[axis] - low[axis]) + 1;
            if (cells > kMaxCellsPerTriangle) {
                large.push_back(t);
                continue;
            }
            for (std::int32_t x = low[0]; x <= high[0]; ++x)
                for (std::int32_t y = low[1]; y <= high[1]; ++y)
                    for (std::int32_t z = low[2]; z <= high[2]; ++z)
                        entries.push_back({{x, y, z}, t});
        }
        std::sort(entries.begin(), entries.end());
        testCells(entries, grid);
        testLarge(large, candidates);
        std::sort(pairs_.begin(), pairs_.end(), [](const TrianglePair& a, const TrianglePair& b) {
            return a.first != b.first ? a.first < b.first : a.second < b.second;
        });
        return std::move(pairs_);
    }

private:
    // Bounding boxes of every triangle; returns the triangles whose corners are all finite
    // (a cloth that blew up has no meaningful intersections to count).
    std::vector<Index> measureBoxes() {
        const auto& triangles = cloth_.triangles.v;
        boxes_.resize(triangles.size());
        std::vector<Index> candidates;
        candidates.reserve(triangles.size());
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            const Vec3& p = cloth_.x[triangles[t][0]];
            const Vec3& q = cloth_.x[triangles[t][1]];
            const Vec3& r = cloth_.x[triangles[t][2]];
            boxes_[t] = {p.cwiseMin(q).cwiseMin(r), p.cwiseMax(q).cwiseMax(r)};
            if (boxes_[t].min.allFinite() && boxes_[t].max.allFinite())
                candidates.push_back(Index(t));
        }
        return candidates;
    }

    Vec3 lowestCorner(const std::vector<Index>& candidates) const {
        Vec3 lowest = boxes_[candidates.front()].min;
        for (Index t : candidates) lowest = lowest.cwiseMin(boxes_[t].min);
        return lowest;
    }

    double meanLargestSide(const std::vector<Index>& candidates) const {
        double sum = 0;
        for (Index t : candidates) sum += double((boxes_[t].max - boxes_[t].min).maxCoeff());
        const double mean = sum / double(candidates.size());
        // All triangles collapsed to points: any size puts equal points in one cell.
        return mean > 0 && std::isfinite(mean) ? mean : 1.0;
    }

    void testPair(Index s, Index t) {
        const auto& triangles = cloth_.triangles.v;
        if (!boxesOverlap(boxes_[s], boxes_[t]) || shareVertex(triangles[s], triangles[t])) return;
        const auto& x = cloth_.x;
        const auto& a = triangles[s];
        const auto& b = triangles[t];
        if (trianglesIntersect(x[a[0]], x[a[1]], x[a[2]], x[b[0]], x[b[1]], x[b[2]]))
            pairs_.push_back({std::min(s, t), std::max(s, t)});
    }

    // Every pair of triangles listed in one cell, in the one cell where their overlap starts.
    void testCells(const std::vector<CellEntry>& entries, const CellGrid& grid) {
        for (std::size_t begin = 0; begin < entries.size();) {
            std::size_t end = begin + 1;
            while (end < entries.size() && entries[end].cell == entries[begin].cell) ++end;
            for (std::size_t i = begin; i < end; ++i) {
                for (std::size_t j = i + 1; j < end; ++j) {
                    const Index s = entries[i].triangle, t = entries[j].triangle;
                    const Vec3 overlapStart = boxes_[s].min.cwiseMax(boxes_[t].min);
                    if (grid.cellOf(overlapStart) != entries[begin].cell) continue;
                    testPair(s, t);
                }
            }
            begin = end;
        }
    }

    // Each large triangle against every other triangle; a pair of large ones once.
    void testLarge(const std::vector<Index>& large, const std::vector<Index>& candidates) {
        std::vector<bool> isLarge(boxes_.size(), false);
        for (Index t : large) isLarge[t] = true;
        for (Index s : large)
            for (Index t : candidates)
                if (t != s && !(isLarge[t] && t < s)) testPair(s, t);
    }

    const Cloth& cloth_;
    std::vector<Box> boxes_;
    std::vector<TrianglePair> pairs_;
};

}  // namespace

std::vector<TrianglePair> intersectingTrianglePairs(const Cloth& cloth) {
    return PairSearch(cloth).run();
}

std::size_t countIntersectingTrianglePairs(const Cloth& cloth) {
    return intersectingTrianglePairs(cloth).size();
}

}  // namespace weft
