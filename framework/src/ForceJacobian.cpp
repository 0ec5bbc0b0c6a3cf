// Force::addJacobians' default: a force without derivatives, constant over a step.
#include <weft/Force.h>
#include <weft/ForceJacobian.h>

namespace weft {

bool Force::addJacobians(const StepContext&, const Cloth&, ForceJacobian&) const { return false; }

}  // namespace weft
