// The derivatives of the report's spring force, for implicit integrators: used by the
// `springs` force and by integrators for any spring source without derivatives of its own.
//
// For spring (i, j) with x = xj - xi, l = |x|, d = x / l, u = vj - vi and
// f_i = (k (l - L0) + c (u . d)) d, differentiating with dd/dx_j = (I - d d^T) / l gives
//     df_i/dx_j = k [(1 - L0 / l)(I - d d^T) + d d^T] + (c / l) [(u . d) I + d u^T](I - d d^T),
//     df_i/dv_j = c d d^T,
// and ForceJacobian's pair form stands for the other three blocks. The damping's position
// term is not symmetric; an integrator that asks for a definite system (ForceJacobian::
// definite) gets it left out, as Baraff and Witkin do, and the transverse stiffness term
// clamped at zero while the spring is compressed.

#include <weft/Cloth.h>
#include <weft/Parallel.h>
#include <weft/SpringJacobians.h>

namespace weft {

void addSpringJacobians(const Cloth& cloth, double stiffnessScale, double dampingScale, int threads,
                        ForceJacobian& jacobian) {
    const SpringArrays& s = cloth.springs;
    const Real kScale = static_cast<Real>(stiffnessScale);
    const Real cScale = static_cast<Real>(dampingScale);
    const bool definite = jacobian.definite;
    const std::size_t first = jacobian.pairs.size();
    jacobian.pairs.resize(first + s.size());
    parallelFor(
        threads, s.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t e = begin; e < end; ++e) {
                ForceJacobian::Pair& pair = jacobian.pairs[first + e];
                pair.i = s.i[e];
                pair.j = s.j[e];
                const Vec3 x = cloth.x[pair.j] - cloth.x[pair.i];
                const Real length = x.norm();
                // Coincident ends: the force is zero there and has no direction to vary along.
                if (!(length > Real(0))) {
                    pair.dfdx.setZero();
                    pair.dfdv.setZero();
                    continue;
                }
                const Vec3 d = x / length;
                const Mat3 along = d * d.transpose();
                const Mat3 across = Mat3::Identity() - along;
                const Real k = kScale * s.stiffness[e];
                const Real c = cScale * s.damping[e];
                Real transverse = Real(1) - s.restLength[e] / length;
                if (definite && transverse < Real(0)) transverse = 0;
                pair.dfdx = k * (transverse * across + along);
                if (!definite) {
                    const Vec3 u = cloth.v[pair.j] - cloth.v[pair.i];
                    pair.dfdx +=
                        (c / length) * (u.dot(d) * Mat3::Identity() + d * u.transpose()) * across;
                }
                pair.dfdv = c * along;
            }
        },
        1024);
}

}  // namespace weft
