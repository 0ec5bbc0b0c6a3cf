#pragma once
// The stateful role: a component that keeps state of its own from one step to the next (pins
// on the move, a collider's pose at the end of the last substep, a broad phase's lists) and
// hands a copy of it over, so that a simulation can go back to an earlier step and go on
// from there as it did the first time (Simulation::snapshot, SimulationSnapshot.h).
//
// State that the component derives again from the cloth and its parameters alone (caches
// keyed on the topology, scratch arrays) is not state in this sense. A component without the
// role is taken to keep none.

#include <cstddef>
#include <memory>

namespace weft {

// What a Stateful component saved: its own type, derived from this, read back by the same
// component type only.
class ComponentState {
public:
    virtual ~ComponentState();
    // Memory held, in bytes, for a cache's bound.
    virtual std::size_t bytes() const = 0;
    // The bytes of this state that `previous` (the state saved before it, or null) does not
    // share with it: a state may share its parts that did not change with the one before.
    virtual std::size_t bytesBeyond(const ComponentState* previous) const {
        return previous == this ? 0 : bytes();
    }
};

class Stateful {
public:
    virtual ~Stateful();

    // A copy of the state as it is now, between two steps. It may share unchanged parts with
    // `previous`, the state this component saved last (or null); returning `previous`
    // itself says nothing changed.
    virtual std::shared_ptr<const ComponentState> saveState(
        const std::shared_ptr<const ComponentState>& previous) const = 0;
    // Puts a state saved by a component of the same type back. A state of another type
    // (dynamic_cast fails) is ignored.
    virtual void restoreState(const ComponentState& state) = 0;
};

}  // namespace weft
