// The `mesh` plugin: a collider made of any triangle mesh file.

#include "MeshCollider.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<weft::mesh::MeshCollider>(
        "mesh", "A triangle mesh from a file (OBJ, PLY, STL, glTF...): a closed solid or an "
                "open sheet, with contact, thickness, friction and motion.");
}

}  // namespace

WEFT_PLUGIN("mesh", "1.0.0", "Mesh collider (any triangle mesh assimp reads)", registerComponents)
