#pragma once
// The mouse's pull on a grabbed particle: a stiff but finite spring from the particle to the
// point under the cursor, critically damped, whose force never exceeds a maximum.
//
// An infinitely stiff pull (the particle put at the cursor) moves one particle of a stiff
// cloth by far more than its springs' rest length in one step, and the cloth crumples; a
// finite force is resisted by the cloth like any other, so the strain stays that of a cloth
// pulled by that force. The spring is taken implicitly over the step (backward Euler on the
// particle alone), so that any stiffness is stable for any mass and step; its limit for an
// infinite stiffness is the force that puts the particle at the cursor in one step. The
// force is held constant over the step: before each step the controller adds F dt / m to
// the particle's velocity, whatever the integrator.

#include <weft/Types.h>

#include <vector>

namespace weft {
struct Cloth;
}

namespace weft::editor {

struct DragSpringSettings {
    double stiffness = 2000.0;  // N/m
    double maxForce = 2.0;      // N

    static constexpr double kMinStiffness = 1.0, kMaxStiffness = 1e7;
    static constexpr double kMinForce = 1e-4, kMaxForce = 1e4;
    // Settings within those ranges (non-finite values give the defaults).
    DragSpringSettings clamped() const;
};

// The particles the spring grips when `particle` is grabbed, nearest first at rest (the
// particle itself first): those within 1.5 rest lengths of the structural springs, and more
// until the free ones weigh at least maxForce / a, where a moves the patch by
// kPatchStepFraction of a rest length in one step of dt (a dt^2 = fraction * rest length):
// the largest pull then moves the patch no faster than a step's constraints follow. That is
// a few particles of a coarse cloth, a larger patch of a fine, stiff one, and the whole cloth
// for a pull far larger than its weight.
std::vector<Index> dragPatch(const Cloth& cloth, Index particle, double maxForce, double dt);
inline constexpr double kPatchStepFraction = 0.25;

// The spring's force on a body of mass `mass` (the patch) at x with velocity v pulled towards
// `target`, over a step of h seconds. Its length never exceeds settings.maxForce. A particle
// without mass (pinned) or a step of 0 gets no force.
Vec3 dragSpringForce(const Vec3& x, const Vec3& v, const Vec3& target, Real mass, Real h,
                     const DragSpringSettings& settings);

}  // namespace weft::editor
