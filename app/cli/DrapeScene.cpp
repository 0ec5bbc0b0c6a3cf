#include "DrapeScene.h"

#include <weft/Pinning.h>
#include <weft/Roles.h>

#include <stdexcept>

namespace weft::cli {

std::string drapeSceneName(int n) { return "drape-" + std::to_string(n); }
std::string swingSceneName(int n) { return "swing-" + std::to_string(n); }

void makeDrape(Scene& preset, int n) {
    GridSpec grid;
    grid.rows = n;
    grid.cols = n;
    grid.width = 2.0;
    grid.height = 2.0;
    grid.origin = Vec3d(0, 0, 0);
    grid.plane = GridSpec::Plane::XZ;
    preset.cloth.grid = grid;
    preset.cloth.mesh.clear();
    preset.cloth.mass = MassSpec{};
    preset.cloth.mass.mode = MassSpec::Mode::Total;
    preset.cloth.mass.value = 1.0;
    preset.name = drapeSceneName(n);

    // The corners are held by the preset's one pinning component, whatever plugin it is.
    const std::vector<WithRole<Pinning>> pins = withRole<Pinning>(preset.components());
    if (pins.size() > 1)
        throw std::invalid_argument("has more than one pins constraint (components with the "
                                    "pinning role); drape-N pins its two corners through exactly "
                                    "one");
    if (pins.empty())
        throw std::invalid_argument("has no pins constraint (a component with the pinning role); "
                                    "drape-N needs one to hold its corners 0 and N - 1");
    // Vertex (0, 0) and (0, N - 1): the two corners of the first row.
    pins.front().role->pinOnly({0, n - 1});
    pins.front().component->setEnabled(true);
}

}  // namespace weft::cli

namespace weft::cli {

void makeSwing(Scene& preset, int n) {
    makeDrape(preset, n);
    preset.name = swingSceneName(n);
    preset.cloth.structural.damping = 0;
    preset.cloth.shear.damping = 0;
    preset.cloth.bend.damping = 0;
    // The parameters by which the standard components damp, each set to what damps nothing.
    const std::pair<const char*, double> undamped[] = {{"damping_rate", 0.0},
                                                       {"viscosity", 1.0},
                                                       {"damping_scale", 0.0}};
    for (Component* component : preset.components())
        for (const auto& [parameter, value] : undamped)
            if (component->params().contains(parameter)) component->params().set(parameter, value);
}

}  // namespace weft::cli
