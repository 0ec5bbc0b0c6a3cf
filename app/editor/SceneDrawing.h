#pragma once
// What the scene's components draw, gathered through their roles between two steps: the
// surfaces of the Drawable ones (colliders) and the lines, arrows and points of the Overlay
// ones. The editor has no code for any component or shape.
//
// A surface is asked for again only when its component's renderRevision() changed, so a
// large collider mesh is not rebuilt at every frame; the meshes are shared, immutable, with
// the frames that show them.

#include <weft/Overlay.h>
#include <weft/RenderMesh.h>
#include <weft/Scene.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace weft::editor {

class SceneDrawing {
public:
    // The enabled components' surfaces and overlays for the cloth as it is now. A component
    // that throws while it draws is left out of the picture; the step reports its failures.
    void gather(const Scene& scene, const Cloth& cloth,
                std::vector<std::shared_ptr<const RenderMesh>>& surfaces, OverlayShapes& overlay);

private:
    struct Surface {
        // Held so that no other component can take its address while the mesh is kept.
        std::shared_ptr<Component> owner;
        std::uint64_t revision = 0;
        std::shared_ptr<const RenderMesh> mesh;
    };
    std::vector<Surface> surfaces_;
};

}  // namespace weft::editor
