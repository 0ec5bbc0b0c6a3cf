#pragma once
// A parallel loop that collects items into one list in the order a serial loop would: the
// range is cut into chunks of a fixed size (weft::parallelChunks), each chunk appends to a
// buffer of its own, and the buffers are joined in chunk order. The chunks do not depend on
// the thread count, nor on which thread ran which, so neither does the joined list. The
// buffers are kept, so that a loop run every substep allocates nothing once they have grown.

#include <weft/Parallel.h>

#include <vector>

namespace weft::self_collision {

template <class T>
class ChunkLists {
public:
    // Clears `result` and runs body(begin, end, list) over [0, count) in chunks of `chunk`,
    // appending to `list`.
    template <class Body>
    void run(int threads, std::size_t count, std::size_t chunk, std::vector<T>& result,
             Body&& body) {
        result.clear();
        const std::size_t chunks = chunkCount(count, chunk);
        if (threads <= 1 || chunks <= 1) {
            if (count > 0) body(std::size_t(0), count, result);
            return;
        }
        if (buffers_.size() < chunks) buffers_.resize(chunks);
        parallelChunks(threads, count, chunk, [&](std::size_t begin, std::size_t end) {
            std::vector<T>& buffer = buffers_[chunkIndex(begin, chunk)];
            buffer.clear();
            body(begin, end, buffer);
        });
        std::size_t total = 0;
        for (std::size_t c = 0; c < chunks; ++c) total += buffers_[c].size();
        result.reserve(total);
        for (std::size_t c = 0; c < chunks; ++c)
            result.insert(result.end(), buffers_[c].begin(), buffers_[c].end());
    }

private:
    std::vector<std::vector<T>> buffers_;
};

}  // namespace weft::self_collision
