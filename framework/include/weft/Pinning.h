#pragma once
// The pinning role: a component that holds particles pinned (inverse mass 0) and lets a front
// end pin, free, release and move them. The editor's mouse and keys and `weft bench` find
// pins through this interface, never by a type or action name, so a third-party pin or
// attachment plugin is dragged, Ctrl+clicked and benchmarked like the standard `pins`.
//
// A component takes the role by deriving from it besides its kind (usually Constraint);
// front ends find it with roleOf<Pinning>(component). Every call runs between steps, with
// the simulation's lock held, and throws ParameterError for a vertex it cannot take.

#include <weft/Types.h>

#include <optional>
#include <vector>

namespace weft {

struct Cloth;

class Pinning {
public:
    virtual ~Pinning();

    // The particles this component holds pinned now.
    virtual std::vector<Index> pinnedVertices() const = 0;
    // Whether it holds this vertex now; by default, whether pinnedVertices() lists it.
    virtual bool holds(Index vertex) const;

    // Pins one more vertex, kept over the next attach (a reset, a rebuilt cloth).
    virtual void pin(Cloth& cloth, Index vertex) = 0;
    // Frees a vertex this component holds: it gets its mass back. Throws ParameterError for
    // a vertex it does not hold.
    virtual void unpin(Cloth& cloth, Index vertex) = 0;
    // Frees every vertex this component holds (the report's key p).
    virtual void release(Cloth& cloth) = 0;
    // Moves a held vertex, or every held vertex together when `vertex` is empty, by `offset`
    // in a straight line over `duration` seconds of simulated time from `time` (0 jumps at
    // once): the report's key m with the arrows. Throws ParameterError for a vertex it does
    // not hold.
    virtual void move(Cloth& cloth, double time, std::optional<Index> vertex, const Vec3& offset,
                      double duration) = 0;
    // From the next attach on, pins exactly these vertices and nothing else (what a benchmark
    // or a preset needs before it builds the cloth).
    virtual void pinOnly(const std::vector<Index>& vertices) = 0;

protected:
    Pinning() = default;
    Pinning(const Pinning&) = default;
    Pinning& operator=(const Pinning&) = default;
};

}  // namespace weft
