#include "DrapeScene.h"

#include <stdexcept>

namespace weft::cli {

std::string drapeSceneName(int n) { return "drape-" + std::to_string(n); }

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

    Constraint* pins = nullptr;
    for (const auto& constraint : preset.constraints) {
        if (constraint->type() != "pins") continue;
        if (pins)
            throw std::invalid_argument("has more than one pins constraint; drape-N pins its two "
                                        "corners through exactly one");
        pins = constraint.get();
    }
    if (!pins)
        throw std::invalid_argument("has no pins constraint; drape-N needs one to hold its corners "
                                    "0 and N - 1");
    // Vertex (0, 0) and (0, N - 1): the two corners of the first row.
    pins->params().set("vertices", IntList{0, n - 1});
    if (pins->params().contains("select")) pins->params().set("select", std::string("none"));
    pins->setEnabled(true);
}

}  // namespace weft::cli
