#pragma once
// The pressure of a gas inside a closed cloth (a pillow, a balloon). Each triangle of area A
// and outward unit normal n is pushed by
//     f = (p_inside - p_outside) A n,
// a third on each of its corners, none on a pinned one. The overpressure is either
//  - `overpressure`: fixed, the `pressure` parameter (a fan keeps a bouncy castle up), or
//  - `ideal_gas`: a fixed amount of gas, p_inside = n R T / V (Boyle's law at a constant
//    temperature), against `outside_pressure`, with the enclosed volume V worked out from
//    the triangles at every evaluation (ClosedSurface.h). `nrt` gives n R T; 0 takes it from the
//    volume when the cloth is attached, n R T = (outside_pressure + pressure) V_0, so that
//    `pressure` is the starting overpressure. Slack cloth settles where p_inside =
//    outside_pressure, at V = n R T / outside_pressure.
//
// A cloth that is not closed and consistently oriented is refused when the component attaches,
// with the first edge at fault; one that tearing opens stops the run, naming the component.
// The triangles may all face in or all face out: the sign of the volume tells which.
//
// Gas against the atmosphere is stiff: squeezing a pillow of volume V, area S and mass M
// changes the force by about outside_pressure S^2 / V per metre, a breathing mode of angular
// frequency sqrt(outside_pressure S^2 / (V M)); an explicit step (xpbd's forces, the Euler
// integrators) needs that times dt below 2. Scenes on xpbd use `overpressure`, or a small
// outside pressure. The force has no derivatives for implicit_euler, which takes it as
// constant over a step.

#include <weft/Force.h>

namespace weft::pressure {

enum class Model { Overpressure, IdealGas };

class Pressure final : public Force {
public:
    Pressure();

    void attach(Cloth& cloth) override;
    void addForces(const StepContext& context, Cloth& cloth) override;

private:
    // Refuses a cloth that encloses no volume; sets the orientation.
    void checkClosed(const Cloth& cloth);
    double gasAmount() const;  // n R T, J

    Model model_ = Model::Overpressure;
    double pressure_ = 100;
    double nrt_ = 0;
    double outsidePressure_ = 101325;

    double orientation_ = 1;  // +1: the triangles face out, -1: they face in
    std::size_t checkedTriangles_ = 0;
    double initialVolume_ = 0;
};

}  // namespace weft::pressure
