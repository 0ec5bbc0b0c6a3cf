#include "Pressure.h"

#include "ClosedSurface.h"

#include <weft/Cloth.h>
#include <weft/Parameter.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace weft::pressure {

Pressure::Pressure() {
    params()
        .enumeration("model", model_, {"overpressure", "ideal_gas"}, Model::Overpressure)
        .group("Gas")
        .help("overpressure: the pressure difference stays `pressure` whatever the volume. "
              "ideal_gas: a fixed amount of gas, p = n R T / V, against `outside_pressure`.");
    params()
        .real("pressure", pressure_, 100.0)
        .range(-1e7, 1e7)
        .unit("Pa")
        .group("Gas")
        .help("overpressure: the inside pressure minus the outside one (negative sucks the "
              "cloth in). ideal_gas with nrt 0: the overpressure at the start, which sets the "
              "amount of gas.");
    params()
        .real("nrt", nrt_, 0.0)
        .range(0.0, 1e12)
        .unit("J")
        .group("Gas")
        .help("ideal_gas: the amount of gas times the gas constant and the temperature, n R T "
              "(Pa·m³); 0 takes (outside_pressure + pressure) times the starting volume.");
    params()
        .real("outside_pressure", outsidePressure_, 101325.0)
        .range(0.0, 1e9)
        .unit("Pa")
        .group("Gas")
        .help("ideal_gas: the pressure of the air outside (101325 Pa at sea level).");
}

void Pressure::checkClosed(const Cloth& cloth) {
    const std::string problem = closedSurfaceProblem(cloth.triangles);
    if (!problem.empty()) throw ParameterError({}, "", problem);
    const double volume = signedVolume(cloth);
    if (!(std::abs(volume) > 0))
        throw ParameterError({}, "", "the cloth's closed surface encloses no volume");
    orientation_ = volume > 0 ? 1 : -1;
    checkedTriangles_ = cloth.triangles.size();
}

void Pressure::attach(Cloth& cloth) {
    checkClosed(cloth);
    initialVolume_ = std::abs(signedVolume(cloth));
    if (model_ == Model::IdealGas && !(gasAmount() > 0)) {
        std::ostringstream text;
        text << "ideal_gas with nrt 0 takes n R T = (outside_pressure + pressure) V_0 = ("
             << outsidePressure_ << " + " << pressure_ << ") Pa x " << initialVolume_
             << " m³, which is not positive: give nrt or a larger pressure";
        throw ParameterError({}, "pressure", text.str());
    }
}

double Pressure::gasAmount() const {
    return nrt_ > 0 ? nrt_ : (outsidePressure_ + pressure_) * initialVolume_;
}

void Pressure::addForces(const StepContext&, Cloth& cloth) {
    if (cloth.triangles.size() != checkedTriangles_) {
        // Tearing removed triangles: the gas has a way out, and no volume holds it.
        try {
            checkClosed(cloth);
        } catch (const ParameterError& e) {
            throw std::runtime_error("the cloth is no longer closed (" + e.detail() + ")");
        }
    }
    double overpressure = pressure_;
    if (model_ == Model::IdealGas) {
        const double volume = orientation_ * signedVolume(cloth);
        if (!(volume > 0)) {
            std::ostringstream text;
            text << "the enclosed volume fell to " << volume
                 << " m³: the surface has collapsed or turned inside out";
            throw std::runtime_error(text.str());
        }
        overpressure = gasAmount() / volume - outsidePressure_;
    }
    // A third of p A n on each corner: A n is half the cross product of two edges.
    const double perCorner = orientation_ * overpressure / 6;
    const std::vector<Real>& invMass = cloth.invMass;
    std::vector<Vec3>& force = cloth.force;
    for (const auto& [a, b, c] : cloth.triangles.v) {
        const Vec3d xa = cloth.x[a].cast<double>();
        const Vec3d areaNormal =
            (cloth.x[b].cast<double>() - xa).cross(cloth.x[c].cast<double>() - xa);
        const Vec3 share = (perCorner * areaNormal).cast<Real>();
        for (Index p : {a, b, c})
            if (invMass[p] > 0) force[p] += share;
    }
}

}  // namespace weft::pressure
