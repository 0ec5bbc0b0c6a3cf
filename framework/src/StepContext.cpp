#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/StepContext.h>

namespace weft {

void StepContext::computeForces(Cloth& cloth) const {
    cloth.clearForces();
    for (Force* force : forces) force->addForces(*this, cloth);
}

}  // namespace weft
