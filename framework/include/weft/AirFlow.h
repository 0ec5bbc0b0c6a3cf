#pragma once
// The air-flow role: a component that knows the velocity of the air around the cloth (a wind
// with its gusts and turbulence). A front end, a test or another component samples the field
// through this interface, with roleOf<AirFlow>(component), never by the component's type
// name, so a third-party wind field is read the same way as the standard `aerodynamics`.

#include <weft/Types.h>

namespace weft {

class AirFlow {
public:
    virtual ~AirFlow();

    // The air's velocity (m/s) at point x (m) and simulated time t (s), from the parameters
    // as they are now. A pure function of its arguments and the parameters: the same bits for
    // the same call whichever thread makes it, so that components may sample it in parallel.
    virtual Vec3d airVelocity(const Vec3d& x, double t) const = 0;

protected:
    AirFlow() = default;
    AirFlow(const AirFlow&) = default;
    AirFlow& operator=(const AirFlow&) = default;
};

}  // namespace weft
