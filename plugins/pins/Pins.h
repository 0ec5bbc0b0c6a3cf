#pragma once
// Pinned particles, as the seed has them: particles of mass 0 (invMass 0) that forces never
// move. The constraint pins the vertices it lists or selects when it attaches, and its
// actions release them (the seed's key p), pin or unpin one vertex, and move pins along a
// straight path (the seed's key m with the arrows).
//
// It takes the Pinning role, through which the editor's mouse and keys and `weft bench` pin,
// free and move vertices (the actions call the same functions), and the Overlay role: the
// path of each pin on the move.

#include <weft/Cloth.h>
#include <weft/Constraint.h>
#include <weft/Overlay.h>
#include <weft/Pinning.h>
#include <weft/Stateful.h>

#include <vector>

namespace weft::pins {

class Pins final : public Constraint, public Pinning, public Overlay, public Stateful {
public:
    // Grid vertex sets, named on the cloth's rows and columns (row 0 on top).
    enum class Select { None, TopCorners, TopRow, Corners };

    Pins();

    // Pins the listed and selected vertices, and those of the named group or colour; frees
    // the ones a previous attach pinned and that are no longer named. Throws ParameterError
    // before changing anything when an index is out of range, a selector needs a grid that
    // the cloth is not, or the cloth has no such group or no vertex of that colour.
    void attach(Cloth& cloth) override;
    // Advances the moves in progress to the end of this substep.
    void project(const StepContext& context, Cloth& cloth) override;
    // Only moves under way change anything: a pinned particle stays where it is otherwise.
    bool projectsAnything() const override { return moving(); }

    // The particles this constraint holds pinned now, in the order they were pinned.
    const std::vector<Index>& pinned() const { return pinned_; }
    bool moving() const { return !motions_.empty(); }

    // Pinning.
    std::vector<Index> pinnedVertices() const override { return pinned_; }
    bool holds(Index vertex) const override;
    void pin(Cloth& cloth, Index vertex) override;
    void unpin(Cloth& cloth, Index vertex) override;
    void release(Cloth& cloth) override;
    void move(Cloth& cloth, double time, std::optional<Index> vertex, const Vec3& offset,
              double duration) override;
    void pinOnly(const std::vector<Index>& vertices) override;

    // Overlay: a line from each moving pin to where its move ends.
    void addOverlay(const Cloth& cloth, OverlayShapes& shapes) const override;

    // Stateful: the pins held and the moves under way.
    std::shared_ptr<const ComponentState> saveState(
        const std::shared_ptr<const ComponentState>& previous) const override;
    void restoreState(const ComponentState& state) override;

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
    std::vector<Index> groupVertices(const Cloth& cloth) const;
    std::vector<Index> colorVertices(const Cloth& cloth) const;
    Index checkedVertex(const Cloth& cloth, std::int64_t vertex, const std::string& what) const;
    void dropMotion(Index particle);

    // The `move` action: by an offset, or so that the moved pins' centroid reaches a target.
    void moveAction(ActionContext& context, const ActionArgs& args);

    IntList vertices_;
    Select select_ = Select::None;
    std::string group_;       // a group of the mesh file (VertexGroups.h), or none
    Vec3d color_ = kNoColor;  // a vertex colour of the mesh file, or kNoColor
    static inline const Vec3d kNoColor = Vec3d(-1, -1, -1);
    struct State;
    std::vector<Index> pinned_;
    std::vector<Motion> motions_;
};

}  // namespace weft::pins
