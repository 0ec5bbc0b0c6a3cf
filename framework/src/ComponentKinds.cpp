// Out-of-line members of the four component kinds. Defining each destructor here gives every
// kind its vtable and type information in libweft, so dynamic_cast works across plugins.
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/PluginApi.h>

namespace weft {

Force::~Force() = default;
std::optional<double> Force::potentialEnergy(const Cloth&) const { return std::nullopt; }

Integrator::~Integrator() = default;

Integrator::Integrator(double defaultDt, double maxDt, int defaultSubsteps) {
    params()
        .real("dt", dt_, defaultDt)
        .range(1e-7, maxDt)
        .unit("s")
        .group("Time")
        .help("Length of one simulation step.");
    params()
        .integer("substeps", substeps_, defaultSubsteps)
        .range(1, 1000)
        .group("Time")
        .help(
            "Substeps per step, each of dt / substeps; constraints and colliders run after each.");
}

Collider::~Collider() = default;

Constraint::~Constraint() = default;
void Constraint::project(const StepContext&, Cloth&) {}
bool Constraint::projectsAnything() const { return true; }
void Constraint::postStep(const StepContext&, Cloth&) {}

ComponentRegistrar::~ComponentRegistrar() = default;

}  // namespace weft
