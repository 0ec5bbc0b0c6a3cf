#pragma once
// A parallel loop that collects items into one list in the order a serial loop would: each
// part of weft::parallelFor appends to a buffer of its own, and the buffers are joined in
// part order. Parts are contiguous ranges in index order, so the joined list does not depend
// on the thread count; the buffers are kept, so that a loop run every substep allocates
// nothing once they have grown.

#include <weft/Parallel.h>

#include <vector>

namespace weft::self_collision {

template <class T>
class PerPartLists {
public:
    // Clears `result` and runs body(begin, end, list) over [0, count), appending to `list`.
    template <class Body>
    void run(int threads, std::size_t count, std::size_t grain, std::vector<T>& result,
             Body&& body) {
        result.clear();
        const int parts = partCount(threads, count, grain);
        if (parts <= 1) {
            if (count > 0) body(std::size_t(0), count, result);
            return;
        }
        buffers_.resize(std::size_t(parts));
        begins_.resize(std::size_t(parts));
        for (int p = 0; p < parts; ++p) {
            buffers_[p].clear();
            begins_[p] = partRange(count, grain, parts, p).first;
        }
        parallelFor(
            threads, count,
            [&](std::size_t begin, std::size_t end) {
                std::size_t part = 0;
                while (part + 1 < begins_.size() && begins_[part + 1] <= begin) ++part;
                body(begin, end, buffers_[part]);
            },
            grain);
        for (int p = 0; p < parts; ++p)
            result.insert(result.end(), buffers_[p].begin(), buffers_[p].end());
    }

private:
    std::vector<std::vector<T>> buffers_;
    std::vector<std::size_t> begins_;
};

}  // namespace weft::self_collision
