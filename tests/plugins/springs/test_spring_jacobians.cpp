// The springs force's derivatives (SpringForce::addJacobians) against central finite
// differences of the force itself, in position and in velocity, on random cloths with
// stretched and compressed springs; the definite form asked for by conjugate-gradient
// solvers (symmetric, -df/dx positive semi-definite, the compressed springs' transverse term
// dropped); the two scales; and a force without derivatives.

#include "TestSupport.h"

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/ForceJacobian.h>
#include <weft/Registry.h>

#include <Eigen/Dense>
#include <QtTest>
#include <cmath>
#include <memory>
#include <random>

using namespace weft;

namespace {

using Dense = Eigen::MatrixXd;

std::shared_ptr<Force> createForce(const std::string& type) {
    auto force =
        std::dynamic_pointer_cast<Force>(test::plugins().create(type, ComponentKind::Force));
    if (!force) qFatal("the %s plugin did not give a Force", type.c_str());
    return force;
}

// The forces on every particle, as one vector of 3 n components.
Eigen::VectorXd forces(Force& force, Cloth& cloth) {
    Force* list[] = {&force};
    StepContext context;
    context.dt = Real(0.001);
    context.forces = list;
    context.computeForces(cloth);
    Eigen::VectorXd f(3 * cloth.particleCount());
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        for (int a = 0; a < 3; ++a) f[Eigen::Index(3 * p + a)] = double(cloth.force[p][a]);
    return f;
}

// The pair blocks expanded into the full 3n x 3n matrices df/dx and df/dv.
void expand(const ForceJacobian& jacobian, std::size_t n, Dense& dfdx, Dense& dfdv) {
    dfdx = Dense::Zero(Eigen::Index(3 * n), Eigen::Index(3 * n));
    dfdv = dfdx;
    for (const ForceJacobian::Pair& pair : jacobian.pairs) {
        const Eigen::Index i = 3 * pair.i, j = 3 * pair.j;
        const Eigen::Matrix3d k = pair.dfdx.cast<double>(), d = pair.dfdv.cast<double>();
        dfdx.block<3, 3>(i, j) += k;
        dfdx.block<3, 3>(j, i) += k;
        dfdx.block<3, 3>(i, i) -= k;
        dfdx.block<3, 3>(j, j) -= k;
        dfdv.block<3, 3>(i, j) += d;
        dfdv.block<3, 3>(j, i) += d;
        dfdv.block<3, 3>(i, i) -= d;
        dfdv.block<3, 3>(j, j) -= d;
    }
}

ForceJacobian jacobianOf(const Force& force, const Cloth& cloth, bool definite) {
    ForceJacobian jacobian;
    jacobian.definite = definite;
    StepContext context;
    context.dt = Real(0.001);
    if (!force.addJacobians(context, cloth, jacobian)) qFatal("the force gave no derivatives");
    return jacobian;
}

// 6 particles in a 1 m box, 12 springs between random pairs with random k, c and rest lengths
// from 0.6 to 1.4 times the current length (stretched and compressed), random velocities.
Cloth randomCloth(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> factor(0.6f, 1.4f);
    std::uniform_int_distribution<int> pick(0, 5);
    Cloth cloth;
    for (int p = 0; p < 6; ++p) cloth.addParticle(Vec3(unit(rng), unit(rng), unit(rng)), 0.1f);
    for (Vec3& v : cloth.v) v = Vec3(unit(rng), unit(rng), unit(rng));
    while (cloth.springs.size() < 12) {
        const Index a = pick(rng), b = pick(rng);
        if (a == b) continue;
        const Real length = (cloth.x[b] - cloth.x[a]).norm();
        cloth.springs.add(a, b, length * factor(rng), 100.0f * factor(rng), 2.0f * factor(rng),
                          SpringKind::Structural);
    }
    return cloth;
}

// Central differences of the float force. In position, step 1e-3 m: truncation ~ h^2 |f'''|
// ~ 1e-6 of the derivatives here, float rounding of f (~1e-7 of the ~40 N forces, a few
// springs per particle) over 2h ~ 1e-2 N/m against entries of some 1e2 N/m: 2e-4 of the
// largest entry bounds both. The force is linear in velocity, so there a step of 0.1 m/s
// has no truncation error and rounding ~ 1e-4 N s/m.
constexpr double kPositionStep = 1e-3, kVelocityStep = 0.1;

Dense differences(Force& force, Cloth& cloth, bool velocity) {
    const double kStep = velocity ? kVelocityStep : kPositionStep;
    const std::size_t n = cloth.particleCount();
    Dense result(Eigen::Index(3 * n), Eigen::Index(3 * n));
    for (std::size_t p = 0; p < n; ++p)
        for (int a = 0; a < 3; ++a) {
            Cloth plus = cloth, minus = cloth;
            (velocity ? plus.v : plus.x)[p][a] += Real(kStep);
            (velocity ? minus.v : minus.x)[p][a] -= Real(kStep);
            // The steps actually taken, after float rounding of the coordinate.
            const double taken = double((velocity ? plus.v : plus.x)[p][a]) -
                                 double((velocity ? minus.v : minus.x)[p][a]);
            result.col(Eigen::Index(3 * p + a)) =
                (forces(force, plus) - forces(force, minus)) / taken;
        }
    return result;
}

}  // namespace

class TestSpringJacobians : public QObject {
    Q_OBJECT
private slots:
    // The exact derivatives, the damping's position term included, are the force's.
    void derivativesMatchFiniteDifferences() {
        auto springs = createForce("springs");
        std::mt19937 rng(20240917);
        for (int trial = 0; trial < 10; ++trial) {
            Cloth cloth = randomCloth(rng);
            Dense dfdx, dfdv;
            expand(jacobianOf(*springs, cloth, false), cloth.particleCount(), dfdx, dfdv);
            const Dense fdx = differences(*springs, cloth, false);
            const Dense fdv = differences(*springs, cloth, true);
            const double scaleX = dfdx.cwiseAbs().maxCoeff(), scaleV = dfdv.cwiseAbs().maxCoeff();
            const double errorX = (dfdx - fdx).cwiseAbs().maxCoeff();
            const double errorV = (dfdv - fdv).cwiseAbs().maxCoeff();
            if (trial == 0)
                qInfo("largest entries %.1f N/m, %.2f N s/m; worst differences %.2e, %.2e", scaleX,
                      scaleV, errorX, errorV);
            QVERIFY(scaleX > 50 && scaleV > 1);
            QVERIFY2(errorX <= 2e-4 * scaleX,
                     qPrintable(QString("trial %1: df/dx off by %2").arg(trial).arg(errorX)));
            QVERIFY2(errorV <= 1e-4 * scaleV,
                     qPrintable(QString("trial %1: df/dv off by %2").arg(trial).arg(errorV)));
        }
    }

    // The definite form: every block symmetric, -df/dx and -df/dv positive semi-definite even
    // with compressed springs; a compressed spring keeps only k d d^T; a stretched spring at
    // rest (no relative velocity) has its exact derivative.
    void definiteFormForConjugateGradients() {
        auto springs = createForce("springs");
        std::mt19937 rng(7);
        for (int trial = 0; trial < 10; ++trial) {
            Cloth cloth = randomCloth(rng);
            const ForceJacobian definite = jacobianOf(*springs, cloth, true);
            const ForceJacobian exact = jacobianOf(*springs, cloth, false);
            for (std::size_t s = 0; s < definite.pairs.size(); ++s) {
                const Mat3& k = definite.pairs[s].dfdx;
                QVERIFY((k - k.transpose()).cwiseAbs().maxCoeff() <=
                        1e-4f * k.cwiseAbs().maxCoeff());
                const Vec3 x = cloth.x[cloth.springs.j[s]] - cloth.x[cloth.springs.i[s]];
                const Vec3 d = x.normalized();
                if (x.norm() < cloth.springs.restLength[s]) {
                    const Mat3 along = cloth.springs.stiffness[s] * d * d.transpose();
                    QVERIFY((k - along).cwiseAbs().maxCoeff() <=
                            1e-4f * along.cwiseAbs().maxCoeff());
                }
                QVERIFY((definite.pairs[s].dfdv - exact.pairs[s].dfdv).norm() <= 1e-6f);
            }
            Dense dfdx, dfdv;
            expand(definite, cloth.particleCount(), dfdx, dfdv);
            const double lowestX =
                Eigen::SelfAdjointEigenSolver<Dense>(-dfdx).eigenvalues().minCoeff();
            const double lowestV =
                Eigen::SelfAdjointEigenSolver<Dense>(-dfdv).eigenvalues().minCoeff();
            QVERIFY2(lowestX >= -1e-3,
                     qPrintable(QString("trial %1: eigenvalue %2").arg(trial).arg(lowestX)));
            QVERIFY(lowestV >= -1e-5);
            // The exact form is indefinite for these compressed springs, or the check above
            // would prove nothing.
            Dense exactX, exactV;
            expand(exact, cloth.particleCount(), exactX, exactV);
            const Dense symmetric = -(exactX + exactX.transpose()) / 2;
            if (trial == 0)
                qInfo("lowest eigenvalue of -df/dx: definite %.3e, exact (symmetric part) %.3e",
                      lowestX,
                      Eigen::SelfAdjointEigenSolver<Dense>(symmetric).eigenvalues().minCoeff());
        }
        // A stretched spring with no relative velocity: definite and exact agree.
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1.5f, 0.5f, -0.2f), 1);
        cloth.springs.add(0, 1, 1.0f, 300.0f, 4.0f, SpringKind::Structural);
        const ForceJacobian definite = jacobianOf(*springs, cloth, true);
        const ForceJacobian exact = jacobianOf(*springs, cloth, false);
        QVERIFY((definite.pairs[0].dfdx - exact.pairs[0].dfdx).norm() <= 1e-4f);
    }

    // A compressed spring in the exact form: -df/dx has the negative transverse eigenvalue
    // k (1 - L0 / l) < 0 that the definite form drops. l = 1, L0 = 2, k = 100: -50 N/m.
    void compressedSpringIsIndefiniteExactly() {
        auto springs = createForce("springs");
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        cloth.addParticle(Vec3(1, 0, 0), 1);
        cloth.springs.add(0, 1, 2.0f, 100.0f, 0.0f, SpringKind::Structural);
        const Mat3 exact = jacobianOf(*springs, cloth, false).pairs[0].dfdx;
        const Mat3 definite = jacobianOf(*springs, cloth, true).pairs[0].dfdx;
        // df_0/dx_1 = k [(1 - L0/l)(I - d d^T) + d d^T] = diag(100, -100, -100).
        QVERIFY((exact - Vec3(100, -100, -100).asDiagonal().toDenseMatrix()).norm() < 1e-3f);
        QVERIFY((definite - Vec3(100, 0, 0).asDiagonal().toDenseMatrix()).norm() < 1e-3f);
    }

    // stiffness_scale multiplies df/dx, damping_scale df/dv.
    void scalesMultiplyTheirTerms() {
        auto springs = createForce("springs");
        std::mt19937 rng(99);
        Cloth cloth = randomCloth(rng);
        const ForceJacobian base = jacobianOf(*springs, cloth, true);
        springs->params().set("stiffness_scale", 2.0);
        springs->params().set("damping_scale", 3.0);
        const ForceJacobian scaled = jacobianOf(*springs, cloth, true);
        for (std::size_t s = 0; s < base.pairs.size(); ++s) {
            QVERIFY((scaled.pairs[s].dfdx - 2.0f * base.pairs[s].dfdx).norm() <=
                    1e-4f * base.pairs[s].dfdx.norm() + 1e-6f);
            QVERIFY((scaled.pairs[s].dfdv - 3.0f * base.pairs[s].dfdv).norm() <=
                    1e-5f * base.pairs[s].dfdv.norm() + 1e-6f);
        }
    }

    // A force without derivatives says so and adds nothing.
    void forcesWithoutDerivativesAddNothing() {
        auto gravity = createForce("gravity");
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 1);
        ForceJacobian jacobian;
        StepContext context;
        QVERIFY(!gravity->addJacobians(context, cloth, jacobian));
        QVERIFY(jacobian.pairs.empty() && jacobian.blocks.empty());
    }
};

QTEST_GUILESS_MAIN(TestSpringJacobians)
#include "test_spring_jacobians.moc"
