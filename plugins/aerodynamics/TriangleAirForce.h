#pragma once
// The force of the air on one triangle, two-sided, as Bullet's soft bodies model it
// (btSoftBody, aerodynamic model F_TwoSidedLiftDrag) with the angular law of NvCloth's wind
// (drag in |cos theta|, lift in cos theta sin theta). With A the triangle's area, n its unit
// normal, v_rel = v_tri - v_air the triangle's velocity relative to the air (v_tri the mean of
// its corners' velocities, v_air the air's at its centroid), v = v_rel / |v_rel| and
// cos theta = n . v:
//     drag  F_d = -1/2 rho C_d A |cos theta| |v_rel|^2 v,
//     lift  F_l =  1/2 rho C_l A |v_rel|^2 cos theta sin theta l,
// where l is the unit vector across v_rel in the plane of v_rel and n, on the side that makes
// the lift push the face the air meets: l = ((n . v) v - n) / sin theta, the direction of
// Bullet's (n x v) x v. The product cos theta l does not change when n does, so either face
// catches the air alike; sin theta l = (n . v) v - n, so the lift is computed without a
// square root and vanishes smoothly face-on (sin theta = 0) and edge-on (cos theta = 0). It
// is largest at 45 degrees, where cos theta sin theta = 1/2. Bullet leaves the lift out
// within 10 degrees of face-on and scales it by |v_rel| rather than |v_rel|^2; the law here
// is the one written above, continuous at every angle.

#include <weft/Types.h>

namespace weft::aerodynamics {

struct AirCoefficients {
    double halfRhoDrag = 0;  // 1/2 rho C_d, kg/m^3
    double halfRhoLift = 0;  // 1/2 rho C_l, kg/m^3
};

// areaNormal: (x_b - x_a) x (x_c - x_a), twice the area along the normal. Returns the whole
// triangle's force, N (zero for a triangle without area or without relative motion).
Vec3d triangleAirForce(const Vec3d& areaNormal, const Vec3d& relativeVelocity,
                       const AirCoefficients& air);

// The derivative of the drag with respect to v_rel at a fixed angle of attack,
//     dF_d/dv_rel ~= -1/2 rho C_d A |cos theta| |v_rel| (I + v v^T),
// for implicit integrators. It is exact along v_rel (F_d is homogeneous of degree 2 in it,
// so dF_d/dv_rel v_rel = 2 F_d), exact face-on, and negative definite, so that the implicit
// system stays positive definite; it leaves out the turn of the angle of attack as v_rel
// turns, whose derivative is not symmetric. The lift, which does no work against v_rel,
// is left out too.
Mat3 triangleDragJacobian(const Vec3d& areaNormal, const Vec3d& relativeVelocity,
                          const AirCoefficients& air);

}  // namespace weft::aerodynamics
