#include "SceneDrawing.h"

#include <weft/Drawable.h>
#include <weft/Roles.h>

#include <algorithm>

namespace weft::editor {

void SceneDrawing::gather(const Scene& scene, const Cloth& cloth,
                          std::vector<std::shared_ptr<const RenderMesh>>& surfaces,
                          OverlayShapes& overlay) {
    std::vector<Surface> kept;
    surfaces.clear();
    overlay = OverlayShapes{};
    for (Component* component : scene.components()) {
        if (!component->enabled()) continue;
        try {
            if (const Drawable* drawable = roleOf<Drawable>(*component)) {
                const std::uint64_t revision = drawable->renderRevision();
                const auto known =
                    std::find_if(surfaces_.begin(), surfaces_.end(),
                                 [&](const Surface& s) { return s.owner.get() == component; });
                Surface surface;
                if (known != surfaces_.end() && known->revision == revision) {
                    surface = *known;
                } else {
                    surface.owner = scene.share(*component);
                    surface.revision = revision;
                    surface.mesh = std::make_shared<const RenderMesh>(drawable->renderMesh());
                }
                if (!surface.mesh->empty()) surfaces.push_back(surface.mesh);
                kept.push_back(std::move(surface));
            }
            if (const Overlay* drawer = roleOf<Overlay>(*component)) {
                OverlayShapes own;
                drawer->addOverlay(cloth, own);
                overlay.lines.insert(overlay.lines.end(), own.lines.begin(), own.lines.end());
                overlay.arrows.insert(overlay.arrows.end(), own.arrows.begin(), own.arrows.end());
                overlay.points.insert(overlay.points.end(), own.points.begin(), own.points.end());
            }
        } catch (...) {
            // Drawing is a view: a plugin's failure here must not take the editor down.
        }
    }
    surfaces_ = std::move(kept);
}

}  // namespace weft::editor
