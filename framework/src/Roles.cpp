// The roles' destructors are their key functions: defined here, the roles' type information
// lives in libweft alone, so dynamic_cast finds a role in a component made by any plugin.

#include <weft/AirFlow.h>
#include <weft/Drawable.h>
#include <weft/Overlay.h>
#include <weft/PartwiseForce.h>
#include <weft/Pinning.h>
#include <weft/SpringSource.h>
#include <weft/Stateful.h>

#include <algorithm>

namespace weft {

Pinning::~Pinning() = default;
SpringSource::~SpringSource() = default;
Drawable::~Drawable() = default;
Overlay::~Overlay() = default;
AirFlow::~AirFlow() = default;
PartwiseForce::~PartwiseForce() = default;
Stateful::~Stateful() = default;
ComponentState::~ComponentState() = default;

bool Pinning::holds(Index vertex) const {
    const std::vector<Index> pinned = pinnedVertices();
    return std::find(pinned.begin(), pinned.end(), vertex) != pinned.end();
}

}  // namespace weft
