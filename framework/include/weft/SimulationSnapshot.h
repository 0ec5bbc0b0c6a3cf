#pragma once
// A simulation's whole state between two steps, to go back to (Simulation::snapshot and
// Simulation::restore): the cloth (positions, velocities, pinned state, springs and triangles
// as tearing left them), time, step count, the time carried by advance(), which events fired,
// and the state of every component that takes the Stateful role. Restoring it and stepping
// gives the same bits as the run that made it did, with the scene's parameters as they are
// at the time of the restore.
//
// A snapshot is immutable once made and may be read from any thread. The parts of the cloth
// that rarely change (rest positions, uvs, masses, springs, triangles, groups) are shared with
// the snapshot given as `previous` when they are the same, so a run kept step by step costs
// about the positions, velocities and inverse masses per step.

#include <weft/Cloth.h>
#include <weft/Stateful.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace weft {

class SimulationSnapshot {
public:
    double time = 0;
    std::int64_t steps = 0;
    double carried = 0;
    std::vector<bool> fired;  // per scene event

    // The cloth as it was: `shape` holds everything but the arrays below (its own x, v,
    // force and invMass are empty).
    std::shared_ptr<const Cloth> shape;
    std::vector<Vec3> x, v;
    std::vector<Real> invMass;
    Vec3 acceleration = Vec3::Zero();
    std::size_t removedSprings = 0;

    // The Stateful components' states, by the component's name and type in the scene.
    struct Saved {
        std::string name, type;
        std::shared_ptr<const ComponentState> state;
    };
    std::vector<Saved> components;

    // The cloth as it was (force zero).
    Cloth cloth() const;
    // The state saved for a component of that name and type, or null.
    const ComponentState* stateOf(const std::string& name, const std::string& type) const;

    // Memory held, in bytes.
    std::size_t bytes() const { return bytesBeyond(nullptr); }
    // The bytes that `previous` (or null) does not share with this one.
    std::size_t bytesBeyond(const SimulationSnapshot* previous) const;
};

}  // namespace weft
