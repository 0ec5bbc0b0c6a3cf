#include <weft/Roles.h>
#include <weft/Simulation.h>
#include <weft/SimulationSnapshot.h>

namespace weft {

namespace {

template <class T>
std::size_t vectorBytes(const std::vector<T>& values) {
    return values.size() * sizeof(T);
}

std::size_t shapeBytes(const Cloth& c) {
    std::size_t bytes =
        vectorBytes(c.restX) + vectorBytes(c.uv) + vectorBytes(c.mass) + vectorBytes(c.color);
    const SpringArrays& s = c.springs;
    bytes += vectorBytes(s.i) + vectorBytes(s.j) + vectorBytes(s.restLength) +
             vectorBytes(s.stiffness) + vectorBytes(s.damping) + vectorBytes(s.kind);
    bytes += vectorBytes(c.triangles.v) + vectorBytes(c.triangles.cornerUV);
    for (const VertexGroup& g : c.groups) bytes += g.name.size() + vectorBytes(g.vertices);
    return bytes;
}

// Whether `cloth` has the shape kept in `shape`: everything but x, v, force and invMass.
bool sameShape(const Cloth& shape, const Cloth& cloth) {
    const SpringArrays& a = shape.springs;
    const SpringArrays& b = cloth.springs;
    if (a.topologyRevision() != b.topologyRevision() || a.i != b.i || a.j != b.j ||
        a.restLength != b.restLength || a.stiffness != b.stiffness || a.damping != b.damping ||
        a.kind != b.kind)
        return false;
    if (shape.triangles.v != cloth.triangles.v ||
        shape.triangles.cornerUV != cloth.triangles.cornerUV)
        return false;
    if (shape.restX != cloth.restX || shape.uv != cloth.uv || shape.mass != cloth.mass ||
        shape.color != cloth.color || shape.gridRows != cloth.gridRows ||
        shape.gridCols != cloth.gridCols || shape.groups.size() != cloth.groups.size())
        return false;
    for (std::size_t g = 0; g < shape.groups.size(); ++g)
        if (shape.groups[g].name != cloth.groups[g].name ||
            shape.groups[g].vertices != cloth.groups[g].vertices)
            return false;
    return true;
}

}  // namespace

Cloth SimulationSnapshot::cloth() const {
    Cloth c = shape ? *shape : Cloth{};
    c.x = x;
    c.v = v;
    c.invMass = invMass;
    c.force.assign(x.size(), Vec3::Zero());
    c.acceleration = acceleration;
    c.removedSprings = removedSprings;
    return c;
}

const ComponentState* SimulationSnapshot::stateOf(const std::string& name,
                                                  const std::string& type) const {
    for (const Saved& saved : components)
        if (saved.name == name && saved.type == type) return saved.state.get();
    return nullptr;
}

std::size_t SimulationSnapshot::bytesBeyond(const SimulationSnapshot* previous) const {
    std::size_t bytes =
        sizeof(*this) + vectorBytes(x) + vectorBytes(v) + vectorBytes(invMass) + fired.size() / 8;
    if (shape && (!previous || previous->shape != shape)) bytes += shapeBytes(*shape);
    for (const Saved& saved : components) {
        if (!saved.state) continue;
        const ComponentState* before =
            previous ? previous->stateOf(saved.name, saved.type) : nullptr;
        bytes += saved.name.size() + saved.type.size() + saved.state->bytesBeyond(before);
    }
    return bytes;
}

SimulationSnapshot Simulation::snapshot(const SimulationSnapshot* previous) const {
    SimulationSnapshot s;
    s.time = time_;
    s.steps = steps_;
    s.carried = carried_;
    s.fired = fired_;
    if (previous && previous->shape && sameShape(*previous->shape, cloth_)) {
        s.shape = previous->shape;
    } else {
        auto shape = std::make_shared<Cloth>(cloth_);
        shape->x.clear();
        shape->v.clear();
        shape->force.clear();
        shape->invMass.clear();
        s.shape = std::move(shape);
    }
    s.x = cloth_.x;
    s.v = cloth_.v;
    s.invMass = cloth_.invMass;
    s.acceleration = cloth_.acceleration;
    s.removedSprings = cloth_.removedSprings;
    for (const Component* c : scene_.components()) {
        const Stateful* stateful = roleOf<Stateful>(*c);
        if (!stateful) continue;
        std::shared_ptr<const ComponentState> before;
        if (previous)
            for (const SimulationSnapshot::Saved& saved : previous->components)
                if (saved.name == c->name() && saved.type == c->type()) before = saved.state;
        s.components.push_back({c->name(), c->type(), stateful->saveState(before)});
    }
    return s;
}

void Simulation::restore(const SimulationSnapshot& snapshot) {
    cloth_ = snapshot.cloth();
    time_ = snapshot.time;
    steps_ = snapshot.steps;
    carried_ = snapshot.carried;
    fired_ = snapshot.fired;
    fired_.resize(scene_.events.size(), false);
    for (Component* c : scene_.components()) {
        Stateful* stateful = roleOf<Stateful>(*c);
        if (!stateful) continue;
        if (const ComponentState* state = snapshot.stateOf(c->name(), c->type()))
            stateful->restoreState(*state);
    }
    // What a track set last, between two steps, is its value at the step's start; a track
    // that refuses its value fails the next step again, where it names the step.
    try {
        scene_.applyTracks(time_);
    } catch (const std::exception&) {
    }
}

}  // namespace weft
