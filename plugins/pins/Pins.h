#pragma once
// Pinned particles, as the seed has them: particles of mass 0 (invMass 0) that forces never
// move. The constraint pins the vertices it lists or selects when it attaches, and its
// actions release them (the seed's key p), pin or unpin one vertex, and move pins along a
// straight path (the seed's key m with the arrows).

#include <weft/Cloth.h>
#include <weft/Constraint.h>

#include <vector>

namespace weft {

class Pins final : public Constraint {
public:
    // Grid vertex sets, named on the cloth's rows and columns (row 0 on top).
    enum class Select { None, TopCorners, TopRow, Corners };

    Pins();

    // Pins the listed and selected vertices; frees the ones a previous attach pinned and
    // that are no longer named. Throws ParameterError before changing anything when an
    // index is out of range or a selector needs a grid that the cloth is not.
    void attach(Cloth& cloth) override;
    // Advances the moves in progress to the end of this substep.
    void project(const StepContext& context, Cloth& cloth) override;

    // The particles this constraint holds pinned now, in the order they were pinned.
    const std::vector<Index>& pinned() const { return pinned_; }
    bool moving() const { return !motions_.empty(); }

private:
    // One pinned particle travelling from `start` by `displacement` over `duration`
    // seconds of simulated time from `startTime`.
    struct Motion {
        Index particle;
        Vec3 start;
        Vec3 displacement;
        double startTime;
        double duration;
    };

    std::vector<Index> resolveVertices(const Cloth& cloth) const;
    Index checkedVertex(const Cloth& cloth, std::int64_t vertex, const std::string& what) const;
    bool holds(Index particle) const;
    void dropMotion(Index particle);

    void release(Cloth& cloth);
    void pinVertex(Cloth& cloth, std::int64_t vertex);
    void unpinVertex(Cloth& cloth, std::int64_t vertex);
    void move(ActionContext& context, const ActionArgs& args);

    IntList vertices_;
    Select select_ = Select::None;
    std::vector<Index> pinned_;
    std::vector<Motion> motions_;
};

}  // namespace weft
