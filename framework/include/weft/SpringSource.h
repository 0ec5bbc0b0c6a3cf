#pragma once
// The spring-source role: a force that applies the cloth's springs (cloth.springs) with its
// own scales of their stiffness and damping. A solver that treats springs as constraints
// (xpbd) or builds its system from them (implicit_euler) finds them through this interface,
// never by the force's type name or parameter names, so a third-party spring force is
// solved the same way as the standard `springs`.
//
// A solver that takes the springs over from a spring source does not call the source's
// addForces(): it applies spring s with stiffness stiffnessScale() * springs.stiffness[s]
// and damping dampingScale() * springs.damping[s], summed over the enabled sources.

namespace weft {

class SpringSource {
public:
    virtual ~SpringSource();

    virtual double stiffnessScale() const = 0;
    virtual double dampingScale() const = 0;

protected:
    SpringSource() = default;
    SpringSource(const SpringSource&) = default;
    SpringSource& operator=(const SpringSource&) = default;
};

}  // namespace weft
