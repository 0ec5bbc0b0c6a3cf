#pragma once
// Splitting a loop over particles or springs between worker threads so that the result never
// depends on the thread count.
//
// The range [0, count) is cut into contiguous parts, one per thread, by a fixed rule; each
// part runs the body once. A component that writes every output element from exactly one
// index, computed in a fixed order, therefore gets bit-identical results for any number of
// threads: the partition decides only who computes an element, never how.
//
//     parallelFor(context.threads, cloth.particleCount(), [&](std::size_t begin, std::size_t end) {
//         for (std::size_t p = begin; p < end; ++p) v[p] += dt * a[p];
//     });
//
// Plugins call this and need no threading flags of their own: libweft runs the parts on a
// persistent pool of threads, the calling thread taking the first part. Waiting threads spin
// briefly, then sleep, so that a loaded machine slows a step down rather than stalling it.

#include <cstddef>
#include <functional>
#include <utility>

namespace weft {

// The grain for loops over particles. Loops that use it split the particles identically,
// so that through a step (packing, forces, integration, the finiteness check) each thread
// keeps working on the same particles, in its own cache.
inline constexpr std::size_t kParticleLoopGrain = 1024;

// The body receives one part [begin, end) per call.
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;

// Runs body over [0, count) in at most `threads` parts and returns when all are done. Part
// boundaries fall on multiples of `grain` (so a vectorised body sees the same blocks
// whatever the thread count) and no part is shorter than `grain` elements except the last:
// give a grain of a few hundred for cheap bodies, so that small loops stay on one thread
// rather than pay for waking another. threads <= 1 runs the body in the calling thread. An
// exception thrown by the body is rethrown here after every part has finished.
void parallelFor(int threads, std::size_t count, const RangeBody& body, std::size_t grain = 1);

// Part `part` of the `parts` that parallelFor would make of [0, count) with this grain.
std::pair<std::size_t, std::size_t> partRange(std::size_t count, std::size_t grain, int parts,
                                              int part);

// How many parts parallelFor makes of [0, count) for `threads` threads and this grain.
int partCount(int threads, std::size_t count, std::size_t grain);

// The number of hardware threads of this machine (at least 1).
int hardwareThreads();

}  // namespace weft
