#include "StepGuard.h"

#include <weft/Parallel.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <sstream>

namespace weft::detail {

std::string stepText(std::int64_t step, double time) {
    std::ostringstream out;
    out.precision(9);
    out << "step " << step << " (t = " << time << " s)";
    return out.str();
}

std::string componentText(const Component& component) {
    std::string text = std::string(componentKindName(component.kind())) + " " + component.name();
    if (component.name() != component.type()) text += " (" + component.type() + ")";
    return text;
}

void rethrowAsStepFailure(const Component& component, const char* call, std::int64_t step,
                          double time) {
    const std::string where =
        stepText(step, time) + ": " + componentText(component) + " threw in " + call + ": ";
    try {
        throw;
    } catch (const std::exception& e) {
        throw SimulationError(where + e.what(), component.type());
    } catch (...) {
        throw SimulationError(where + "an exception that is not a std::exception",
                              component.type());
    }
}

// An AVX2 version beside the baseline one, picked when the library loads: the check runs
// after every force evaluation and every explicit step, over memory still in the cache.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
__attribute__((target_clones("avx2", "default")))
#endif
bool allFinite(const std::vector<Vec3>& values, std::size_t begin, std::size_t end) {
    end = std::min(end, values.size());
    if (begin >= end) return true;
    const Real* components = values[begin].data();
    const std::size_t count = 3 * (end - begin);
    // A float is an infinity or a NaN when its exponent bits are all set, that is when its
    // magnitude bits are at least 0x7f800000: adding 0x00800000 then carries into the sign
    // bit, which no magnitude of a finite float reaches. An OR of those sums is one vector
    // loop of three operations a lane.
    std::uint32_t carries = 0;
    for (std::size_t k = 0; k < count; ++k)
        carries |= (std::bit_cast<std::uint32_t>(components[k]) & 0x7fffffffu) + 0x00800000u;
    return (carries & 0x80000000u) == 0;
}

bool allFinite(const std::vector<Vec3>& values, int threads) {
    std::atomic<bool> finite{true};
    parallelFor(
        threads, values.size(),
        [&](std::size_t begin, std::size_t end) {
            if (!allFinite(values, begin, end)) finite.store(false, std::memory_order_relaxed);
        },
        kParticleLoopGrain);
    return finite.load();
}

std::optional<std::size_t> firstNonFinite(const std::vector<Vec3>& values) {
    for (std::size_t p = 0; p < values.size(); ++p)
        if (!values[p].allFinite()) return p;
    return std::nullopt;
}

std::string vectorText(const Vec3& value) {
    std::ostringstream out;
    out << "(" << value.x() << ", " << value.y() << ", " << value.z() << ")";
    return out.str();
}

}  // namespace weft::detail
