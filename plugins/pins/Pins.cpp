#include "Pins.h"

#include <weft/VertexGroups.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace weft::pins {

namespace {

// A move is complete when the substep ends within this fraction of a substep of its end
// time: accumulated float substeps never land exactly on `duration`, and one extra substep
// at near-zero velocity would be a visible stutter.
constexpr double kEndTolerance = 1e-3;

ParamSpec argSpec(std::string name, ParamType type, ParamValue def, std::string unit,
                  std::string help) {
    ParamSpec spec;
    spec.name = std::move(name);
    spec.type = type;
    spec.defaultValue = std::move(def);
    spec.unit = std::move(unit);
    spec.help = std::move(help);
    return spec;
}

ParamSpec vertexArg(std::string help, std::int64_t min) {
    ParamSpec spec = argSpec("vertex", ParamType::Int, std::int64_t(min), "", std::move(help));
    spec.min = static_cast<double>(min);
    return spec;
}

}  // namespace

Pins::Pins() {
    params()
        .intList("vertices", vertices_, {})
        .min(0)
        .group("Pins")
        .help("Indices of the vertices held fixed (mass 0).");
    params()
        .enumeration("select", select_, {"none", "top_corners", "top_row", "corners"}, Select::None)
        .group("Pins")
        .help("Grid vertices pinned besides the list: the top corners, the top row or all four "
              "corners.");
    params()
        .string("group", group_, "")
        .group("Pins")
        .help("A group of the mesh file whose vertices are pinned besides the list: an OBJ `g` "
              "group or `o` object, a glTF node (empty: none).");
    params()
        .vec3("color", color_, kNoColor)
        .group("Pins")
        .help("Vertices of the mesh file with this colour (r, g, b from 0 to 1, within half a "
              "step of 8 bits) are pinned besides the list; (-1, -1, -1): none.");

    addAction(Action{"release",
                     "Gives every pin of this constraint its mass back: the cloth falls.",
                     {},
                     [this](ActionContext& context, const ActionArgs&) {
                         release(context.cloth);
                     }});
    addAction(Action{"pin",
                     "Pins one more vertex and adds it to the list.",
                     {vertexArg("Index of the vertex to pin.", 0)},
                     [this](ActionContext& context, const ActionArgs& args) {
                         pin(context.cloth,
                             checkedVertex(context.cloth, std::get<std::int64_t>(args.at("vertex")),
                                           "pin"));
                     }});
    addAction(Action{"unpin",
                     "Frees one pinned vertex (it gets its mass back) and removes it from "
                     "the pins.",
                     {vertexArg("Index of the pinned vertex to free.", 0)},
                     [this](ActionContext& context, const ActionArgs& args) {
                         unpin(context.cloth,
                               checkedVertex(context.cloth,
                                             std::get<std::int64_t>(args.at("vertex")), "unpin"));
                     }});

    ParamSpec duration =
        argSpec("duration", ParamType::Real, 0.5, "s", "Time the move takes; 0 jumps at once.");
    duration.min = 0.0;
    addAction(Action{
        "move",
        "Moves pins in a straight line at constant velocity, by an offset or to a target.",
        {vertexArg("Pinned vertex to move; -1 moves every pin of this constraint together.", -1),
         argSpec("offset", ParamType::Vec3, Vec3d(Vec3d::Zero()), "m",
                 "Displacement, used unless to_target is set."),
         argSpec("target", ParamType::Vec3, Vec3d(Vec3d::Zero()), "m",
                 "Where the vertex (or the centroid of all pins) ends, used with to_target."),
         argSpec("to_target", ParamType::Bool, false, "",
                 "Move to `target` instead of by `offset`."),
         duration},
        [this](ActionContext& context, const ActionArgs& args) { moveAction(context, args); }});
}

Index Pins::checkedVertex(const Cloth& cloth, std::int64_t vertex, const std::string& what) const {
    const auto n = static_cast<std::int64_t>(cloth.particleCount());
    if (vertex < 0 || vertex >= n) {
        throw ParameterError(name(), what,
                             "vertex " + std::to_string(vertex) +
                                 " is out of range: the cloth has " + std::to_string(n) +
                                 " particles (0 to " + std::to_string(n - 1) + ")");
    }
    return static_cast<Index>(vertex);
}

std::vector<Index> Pins::resolveVertices(const Cloth& cloth) const {
    std::vector<Index> result;
    std::vector<char> taken(cloth.particleCount(), 0);
    const auto add = [&](Index p) {
        if (!taken[p]) {
            taken[p] = 1;
            result.push_back(p);
        }
    };
    for (std::int64_t vertex : vertices_) add(checkedVertex(cloth, vertex, "vertices"));
    for (Index p : groupVertices(cloth)) add(p);
    for (Index p : colorVertices(cloth)) add(p);
    if (select_ == Select::None) return result;

    const int rows = cloth.gridRows, cols = cloth.gridCols;
    if (rows <= 0 || cols <= 0 ||
        static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != cloth.particleCount()) {
        throw ParameterError(
            name(), "select",
            "'" + params().getString("select") +
                "' names grid vertices, but the cloth is not a grid (" +
                std::to_string(cloth.particleCount()) +
                " particles, no rows and columns); list them in `vertices` instead");
    }
    const auto at = [cols](int r, int c) { return static_cast<Index>(r * cols + c); };
    switch (select_) {
    case Select::None: break;
    case Select::TopCorners:
        add(at(0, 0));
        add(at(0, cols - 1));
        break;
    case Select::TopRow:
        for (int c = 0; c < cols; ++c) add(at(0, c));
        break;
    case Select::Corners:
        add(at(0, 0));
        add(at(0, cols - 1));
        add(at(rows - 1, 0));
        add(at(rows - 1, cols - 1));
        break;
    }
    return result;
}

std::vector<Index> Pins::groupVertices(const Cloth& cloth) const {
    if (group_.empty()) return {};
    const VertexGroup* group = findGroup(cloth, group_);
    if (!group)
        throw ParameterError(name(), "group",
                             "the cloth has no group '" + group_ +
                                 "' (its mesh file's groups: " + groupNames(cloth) + ")");
    return group->vertices;
}

std::vector<Index> Pins::colorVertices(const Cloth& cloth) const {
    if (color_ == kNoColor) return {};
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", color_.x(), color_.y(), color_.z());
    if (cloth.color.empty())
        throw ParameterError(name(), "color",
                             std::string("no vertex has the colour ") + text +
                                 ": the cloth's mesh file has no vertex colours");
    std::vector<Index> found = verticesOfColor(cloth, color_);
    if (found.empty())
        throw ParameterError(name(), "color", std::string("no vertex has the colour ") + text);
    return found;
}

void Pins::attach(Cloth& cloth) {
    std::vector<Index> wanted = resolveVertices(cloth);  // throws before anything changes
    // A reattach after the list changed must free what is no longer named. On a freshly
    // built cloth these particles are free already and unpin() leaves them as they are.
    std::vector<char> keep(cloth.particleCount(), 0);
    for (Index p : wanted) keep[p] = 1;
    for (Index p : pinned_)
        if (static_cast<std::size_t>(p) < cloth.particleCount() && !keep[p]) cloth.unpin(p);
    for (Index p : wanted) cloth.pin(p);
    pinned_ = std::move(wanted);
    motions_.clear();
}

bool Pins::holds(Index particle) const {
    return std::find(pinned_.begin(), pinned_.end(), particle) != pinned_.end();
}

void Pins::dropMotion(Index particle) {
    std::erase_if(motions_, [particle](const Motion& m) { return m.particle == particle; });
}

void Pins::release(Cloth& cloth) {
    for (Index p : pinned_)
        if (static_cast<std::size_t>(p) < cloth.particleCount()) cloth.unpin(p);
    pinned_.clear();
    motions_.clear();
}

void Pins::pin(Cloth& cloth, Index vertex) {
    const Index p = checkedVertex(cloth, vertex, "pin");
    if (std::find(vertices_.begin(), vertices_.end(), vertex) == vertices_.end()) {
        vertices_.push_back(vertex);
        params().touch();
    }
    if (!holds(p)) pinned_.push_back(p);
    cloth.pin(p);
}

void Pins::unpin(Cloth& cloth, Index vertex) {
    const Index p = checkedVertex(cloth, vertex, "unpin");
    if (!holds(p)) {
        throw ParameterError(name(), "unpin",
                             "vertex " + std::to_string(vertex) + " is not pinned by " + name());
    }
    const bool listed = std::find(vertices_.begin(), vertices_.end(), vertex) != vertices_.end();
    if (!listed && (select_ != Select::None || !group_.empty() || color_ != kNoColor)) {
        // The vertex came from the selector, the group or the colour: spell the pins out as
        // a list so that the edit survives the next attach (reset, rebuild).
        vertices_.assign(pinned_.begin(), pinned_.end());
        select_ = Select::None;
        group_.clear();
        color_ = kNoColor;
    }
    std::erase(vertices_, vertex);
    params().touch();
    std::erase(pinned_, p);
    dropMotion(p);
    cloth.unpin(p);
}

void Pins::moveAction(ActionContext& context, const ActionArgs& args) {
    Cloth& cloth = context.cloth;
    const std::int64_t vertex = std::get<std::int64_t>(args.at("vertex"));
    std::optional<Index> moved;
    if (vertex >= 0) moved = checkedVertex(cloth, vertex, "move");
    Vec3 offset = std::get<Vec3d>(args.at("offset")).cast<Real>();
    if (std::get<bool>(args.at("to_target"))) {
        // So that the moved pins' centroid (the vertex itself when there is one) lands on the
        // target.
        const std::vector<Index> pins = moved ? std::vector<Index>{*moved} : pinned_;
        if (pins.empty()) return;
        Vec3d centroid = Vec3d::Zero();
        for (Index p : pins) centroid += cloth.x[p].cast<double>();
        centroid /= static_cast<double>(pins.size());
        offset = (std::get<Vec3d>(args.at("target")) - centroid).cast<Real>();
    }
    move(cloth, context.time, moved, offset, std::get<double>(args.at("duration")));
}

void Pins::move(Cloth& cloth, double time, std::optional<Index> vertex, const Vec3& offset,
                double duration) {
    std::vector<Index> moved;
    if (!vertex) {
        moved = pinned_;
    } else {
        const Index p = checkedVertex(cloth, *vertex, "move");
        if (!holds(p)) {
            throw ParameterError(name(), "move",
                                 "vertex " + std::to_string(*vertex) + " is not pinned by " +
                                     name() + "; pin it first");
        }
        moved.push_back(p);
    }
    // All moved pins travel together, by the same offset.
    for (Index p : moved) {
        dropMotion(p);
        if (duration <= 0) {
            cloth.x[p] += offset;
            cloth.v[p].setZero();
        } else {
            motions_.push_back(Motion{p, cloth.x[p], offset, time, duration});
        }
    }
}

void Pins::pinOnly(const std::vector<Index>& vertices) {
    vertices_.assign(vertices.begin(), vertices.end());
    select_ = Select::None;
    group_.clear();
    color_ = kNoColor;
    params().touch();
}

void Pins::addOverlay(const Cloth& cloth, OverlayShapes& shapes) const {
    const Vec3 pathColor(0.95f, 0.35f, 0.3f);
    for (const Motion& m : motions_) {
        const auto p = static_cast<std::size_t>(m.particle);
        if (p < cloth.particleCount())
            shapes.arrows.push_back({cloth.x[p], m.start + m.displacement, pathColor});
    }
}

void Pins::project(const StepContext& context, Cloth& cloth) {
    if (motions_.empty()) return;
    // Time is taken from the substep's end rather than accumulated, so that a solver that
    // projects several times per substep does not advance the move more than once.
    const double end = context.time + static_cast<double>(context.dt);
    const double tolerance = kEndTolerance * static_cast<double>(context.dt);
    for (const Motion& m : motions_) {
        const auto p = static_cast<std::size_t>(m.particle);
        if (p >= cloth.particleCount() || !cloth.isPinned(m.particle)) continue;
        const double elapsed = end - m.startTime;
        if (elapsed + tolerance >= m.duration) {
            cloth.x[p] = m.start + m.displacement;
            cloth.v[p].setZero();
        } else {
            const Real fraction = static_cast<Real>(std::max(0.0, elapsed) / m.duration);
            cloth.x[p] = m.start + fraction * m.displacement;
            cloth.v[p] = m.displacement / static_cast<Real>(m.duration);
        }
    }
    std::erase_if(motions_, [&](const Motion& m) {
        const auto p = static_cast<std::size_t>(m.particle);
        return p >= cloth.particleCount() || !cloth.isPinned(m.particle) ||
               end - m.startTime + tolerance >= m.duration;
    });
}

struct Pins::State final : ComponentState {
    std::vector<Index> pinned;
    std::vector<Motion> motions;
    std::size_t bytes() const override {
        return sizeof(*this) + pinned.size() * sizeof(Index) + motions.size() * sizeof(Motion);
    }
};

std::shared_ptr<const ComponentState> Pins::saveState(
    const std::shared_ptr<const ComponentState>& previous) const {
    // Unchanged from step to step but while pins move or a pin is edited: shared then.
    if (const auto* before = dynamic_cast<const State*>(previous.get());
        before && before->pinned == pinned_ && motions_.empty() && before->motions.empty())
        return previous;
    auto state = std::make_shared<State>();
    state->pinned = pinned_;
    state->motions = motions_;
    return state;
}

void Pins::restoreState(const ComponentState& state) {
    const auto* saved = dynamic_cast<const State*>(&state);
    if (!saved) return;
    pinned_ = saved->pinned;
    motions_ = saved->motions;
}

}  // namespace weft::pins
