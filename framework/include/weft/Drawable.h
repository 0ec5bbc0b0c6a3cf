#pragma once
// The drawable role: a component that shows a surface in the scene (a collider's solid). The
// editor draws every enabled drawable component from its render mesh, with no code for any
// shape, so a new collider (a mesh, a capsule) is drawn without a framework or editor change.
//
// A component takes the role by deriving from it besides its kind; front ends find it with
// roleOf<Drawable>(component). Both calls run between steps, with the simulation's lock held.

#include <weft/RenderMesh.h>

#include <cstdint>

namespace weft {

class Drawable {
public:
    virtual ~Drawable();

    // Changes whenever renderMesh() would return another mesh (a parameter changed, the
    // collider moved): the front end asks for the mesh again only then. A shape made from
    // its parameters alone returns params().revision().
    virtual std::uint64_t renderRevision() const = 0;
    // The surface as it is now, in world space.
    virtual RenderMesh renderMesh() const = 0;

protected:
    Drawable() = default;
    Drawable(const Drawable&) = default;
    Drawable& operator=(const Drawable&) = default;
};

}  // namespace weft
