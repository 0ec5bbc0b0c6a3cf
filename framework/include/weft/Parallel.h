#pragma once
// Splitting a loop over particles or springs between worker threads so that the result never
// depends on the thread count.
//
// A loop's range is cut into pieces by a fixed rule, and each piece runs the body once. A
// component that writes every output element from exactly one index, computed in a fixed
// order, therefore gets bit-identical results for any number of threads: the cut decides only
// who computes an element, never how.
//
//     parallelFor(context.threads, cloth.particleCount(), [&](std::size_t begin, std::size_t end) {
//         for (std::size_t p = begin; p < end; ++p) v[p] += dt * a[p];
//     });
//
// Three cuts:
// - parallelFor: one contiguous part per thread, for loops whose parts keep per-part data
//   (the springs' layout) or whose work is even;
// - parallelChunks: chunks of a fixed size whatever the thread count, for uneven work and for
//   loops that collect results per chunk (chunkIndex() names a chunk's own output slot);
// - parallelPhases: several such loops one after the other, each finishing before the next
//   starts, handed to the pool once (a Gauss-Seidel sweep over groups of constraints).
//
// However the range is cut, the pieces are claimed one at a time by whichever thread comes
// free, the calling thread taking the first: a worker whose core is busy elsewhere (a loaded
// machine, a virtual CPU the hypervisor holds back) takes fewer pieces, or none, and costs
// nothing but its share of parallelism. Plugins call these and need no threading flags of
// their own: libweft runs the pieces on a persistent pool of threads. Waiting threads spin
// briefly, then sleep, so that a loaded machine slows a step down rather than stalling it.

#include <cstddef>
#include <functional>
#include <span>
#include <utility>

namespace weft {

// The grain for loops over particles. Loops that use it split the particles identically,
// so that through a step (packing, forces, integration, the finiteness check) each thread
// keeps working on the same particles, in its own cache.
inline constexpr std::size_t kParticleLoopGrain = 1024;

// The body receives one piece [begin, end) per call.
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;

// Runs body over [0, count) in at most `threads` parts and returns when all are done. Part
// boundaries fall on multiples of `grain` (so a vectorised body sees the same blocks
// whatever the thread count) and no part is shorter than `grain` elements except the last:
// give a grain of a few hundred for cheap bodies, so that small loops stay on one thread
// rather than pay for waking another. threads <= 1 runs the body in the calling thread. An
// exception thrown by the body is rethrown here after every part has finished (the lowest
// part's, when several throw).
void parallelFor(int threads, std::size_t count, const RangeBody& body, std::size_t grain = 1);

// Part `part` of the `parts` that parallelFor would make of [0, count) with this grain.
std::pair<std::size_t, std::size_t> partRange(std::size_t count, std::size_t grain, int parts,
                                              int part);

// How many parts parallelFor makes of [0, count) for `threads` threads and this grain.
int partCount(int threads, std::size_t count, std::size_t grain);

// Runs body over [0, count) cut into chunks of `chunk` elements (the last may be shorter),
// the same chunks for any thread count, and returns when all are done. Give chunks of a few
// microseconds of work: small enough that a thread finishing early finds more to do, large
// enough that claiming one (a few hundred nanoseconds when threads contend) stays small.
// Exceptions as parallelFor's (the lowest chunk's).
void parallelChunks(int threads, std::size_t count, std::size_t chunk, const RangeBody& body);

// The number of chunks of [0, count), and the chunk that starts at `begin`.
inline std::size_t chunkCount(std::size_t count, std::size_t chunk) {
    return chunk == 0 ? count : (count + chunk - 1) / chunk;
}
inline std::size_t chunkIndex(std::size_t begin, std::size_t chunk) {
    return chunk == 0 ? begin : begin / chunk;
}

// One loop of a parallelPhases sweep: [0, count) in chunks of `chunk` elements.
struct Phase {
    std::size_t count = 0;
    std::size_t chunk = 1;
};
using PhaseBody = std::function<void(std::size_t phase, std::size_t begin, std::size_t end)>;

// Runs body(p, begin, end) over the chunks of every phase p in order: every chunk of phase p
// has finished before any chunk of phase p + 1 starts, as if each phase were a parallelChunks
// call of its own, but the pool is handed the whole sweep at once and the threads wait for
// each other only between phases. Exceptions as parallelChunks's.
void parallelPhases(int threads, std::span<const Phase> phases, const PhaseBody& body);

// The number of hardware threads of this machine (at least 1).
int hardwareThreads();

}  // namespace weft
