#pragma once
// The seed's wind: one constant force added to every free particle, with an optional
// deterministic gust along the same direction,
//     F(t) = force + gust_amplitude sin(2 pi gust_frequency t) force / |force|,
// evaluated at the start of the substep. Deterministic so that a scene replays identically.
// Its overlay is an arrow along the force above the cloth.

#include <weft/Force.h>
#include <weft/Overlay.h>

namespace weft::wind {

class Wind : public Force, public Overlay {
public:
    Wind();

    void addForces(const StepContext& context, Cloth& cloth) override;
    void addOverlay(const Cloth& cloth, OverlayShapes& shapes) const override;

    // The force on each free particle at time t, N.
    Vec3d forceAt(double t) const;

private:
    Vec3d force_ = Vec3d(0.002, 0, 0.0008);
    double gustAmplitude_ = 0;
    double gustFrequency_ = 0.5;
};

}  // namespace weft::wind
