// The aerodynamics force against values worked out by hand: a plate held in a 10 m/s wind
// feels 1/2 rho C_d A v^2 = 61.25 N face-on whatever its tessellation, nothing edge-on, and at
// 45 degrees a lift of 1/2 rho C_l A v^2 / 2; either face alike; a third of each triangle's
// force on each corner and none on a pinned one; a cloth moving with the air feels nothing.
// Falling sheets reach the terminal velocities sqrt(2 m g / (rho C_d A |cos theta|)):
// 4.002 m/s face-down, 5.659 m/s tilted by 60 degrees. The drag's derivatives against finite
// differences of the force; stability at 30 m/s in xpbd and, where an explicit step diverges,
// in implicit_euler; the overlay's arrows along the air.

#include "CreateComponent.h"
#include "TestSupport.h"

#include <weft/AirFlow.h>
#include <weft/Cloth.h>
#include <weft/ClothBuilder.h>
#include <weft/Force.h>
#include <weft/ForceJacobian.h>
#include <weft/Integrator.h>
#include <weft/Overlay.h>
#include <weft/Roles.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>
#include <weft/Stats.h>

#include <Eigen/Dense>
#include <QtTest>
#include <cmath>
#include <memory>
#include <numbers>

using namespace weft;
using test::create;

namespace {

constexpr double kRho = 1.225;  // kg/m^3, the default density
constexpr double kG = 9.81;     // m/s^2, the gravity plugin's default

std::shared_ptr<Force> createAir(double drag = 1.0, double lift = 0.0) {
    auto air = create<Force>("aerodynamics");
    air->params().set("drag_coefficient", drag);
    air->params().set("lift_coefficient", lift);
    return air;
}

// A square plate of side 1 m (1 m^2) centred at the origin, `n` x `n` vertices, 1 kg, with
// its normal along `normal`: a grid in the xz plane (normal y) turned onto it.
Cloth plate(const Vec3d& normal, int n = 11) {
    GridSpec grid;
    grid.rows = grid.cols = n;
    grid.width = grid.height = 1.0;
    grid.origin = Vec3d(-0.5, 0, -0.5);
    grid.plane = GridSpec::Plane::XZ;
    Cloth cloth = buildGridGeometry(grid);
    MassSpec mass;
    mass.value = 1.0;
    assignMasses(cloth, mass);
    const Eigen::Quaterniond turn =
        Eigen::Quaterniond::FromTwoVectors(Vec3d::UnitY(), normal.normalized());
    for (Vec3& x : cloth.x) x = (turn * x.cast<double>()).cast<Real>();
    return cloth;
}

// The unit normal at `degrees` from +z in the yz plane, tipped towards +y.
Vec3d tilted(double degrees) {
    const double a = degrees * std::numbers::pi / 180;
    return Vec3d(0, std::sin(a), std::cos(a));
}

void evaluate(Force& force, Cloth& cloth, double time = 0, int threads = 1) {
    Force* list[] = {&force};
    StepContext context;
    context.time = time;
    context.dt = Real(1.0 / 600);
    context.threads = threads;
    context.forces = list;
    context.computeForces(cloth);
}

Vec3d totalForce(const Cloth& cloth) {
    Vec3d sum = Vec3d::Zero();
    for (const Vec3& f : cloth.force) sum += f.cast<double>();
    return sum;
}

Vec3d heldPlateForce(Force& air, const Vec3d& normal, int n = 11) {
    Cloth cloth = plate(normal, n);
    evaluate(air, cloth);
    return totalForce(cloth);
}

// A horizontal 1 m^2, 1 kg sheet under gravity in still air, C_d = 1, no other damping, on
// xpbd at 60 Hz with 10 substeps or on implicit_euler at 60 Hz: a 9 x 9 grid of stiff springs
// (10^5 N/m, the scenes' structural stiffness), or a single triangle (tests/data/
// triangle_1m2.obj), which its three edges keep rigid and flat.
enum class Sheet { Grid, Triangle };

Scene fallingSheet(Sheet sheet, const std::string& integrator) {
    Scene scene;
    if (sheet == Sheet::Grid) {
        GridSpec grid;
        grid.rows = grid.cols = 9;
        grid.width = grid.height = 1.0;
        grid.origin = Vec3d(-0.5, 0, -0.5);
        grid.plane = GridSpec::Plane::XZ;
        scene.cloth.grid = grid;
    } else {
        scene.cloth.mesh = test::dataPath("triangle_1m2.obj");
    }
    scene.cloth.mass.value = 1.0;
    scene.cloth.structural = {true, 1e5, 1};
    scene.cloth.shear = {true, 1e5, 1};
    scene.cloth.bend = {true, 1e3, 0.1};
    scene.integrator = create<Integrator>(integrator);
    scene.integrator->params().set("dt", 1.0 / 60);
    if (integrator == "xpbd") {
        scene.integrator->params().set("substeps", std::int64_t(10));
        scene.integrator->params().set("damping_rate", 0.0);
    }
    scene.forces.push_back(create<Force>("springs"));
    scene.forces.push_back(create<Force>("gravity"));
    scene.forces.push_back(createAir(1.0, 0.0));
    return scene;
}

// The sheet's velocity: the mass-weighted mean of its particles'.
Vec3d meanVelocity(const Cloth& cloth) {
    Vec3d momentum = Vec3d::Zero();
    double mass = 0;
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        momentum += double(cloth.mass[p]) * cloth.v[p].cast<double>();
        mass += double(cloth.mass[p]);
    }
    return momentum / mass;
}

// The sheet's velocity after falling for `seconds`, tilted first by `degrees` about the x
// axis through its centroid and lifted to `height`. xpbd derives velocities from differences
// of float positions, which lose bits as the sheet falls away from the origin (at 16 m a
// velocity below about 1.7 % of the terminal one no longer changes a position), so a test
// starts the sheet as high above the origin as it will end below it. The masses are lumped as the
// drag is, a third of each triangle's on each of its corners (the mesh builder's rule; the grid's,
// a quarter of each cell on each corner, would load its corners unevenly and twist it), so that
// every particle has the same drag per kilogram and a flat sheet falls without bending.
Vec3d fallAndMeasure(Sheet sheet, double degrees, const std::string& integrator, double seconds,
                     double height) {
    Scene scene = fallingSheet(sheet, integrator);
    Simulation simulation(scene);
    Cloth& cloth = simulation.cloth();
    std::vector<double> share(cloth.particleCount(), 0.0);
    double area = 0;
    for (const auto& [a, b, c] : cloth.triangles.v) {
        const double third = (cloth.x[b] - cloth.x[a])
                                 .cast<double>()
                                 .cross((cloth.x[c] - cloth.x[a]).cast<double>())
                                 .norm() /
                             6;
        for (Index p : {a, b, c}) share[std::size_t(p)] += third;
        area += 3 * third;
    }
    Vec3d centroid = Vec3d::Zero();
    for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
        cloth.mass[p] = Real(share[p] / area);  // of 1 kg
        cloth.unpin(Index(p));
        centroid += cloth.x[p].cast<double>() / double(cloth.particleCount());
    }
    // Rest lengths stay as built: the turn keeps every distance.
    const Eigen::AngleAxisd turn(degrees * std::numbers::pi / 180, Vec3d::UnitX());
    const Vec3d lift(0, height, 0);
    for (Vec3& x : cloth.x)
        x = (lift + centroid + turn * (x.cast<double>() - centroid)).cast<Real>();
    const long steps = std::lround(seconds * 60);
    for (long s = 0; s < steps; ++s) simulation.step();
    return meanVelocity(simulation.cloth());
}

// The blocks and pairs expanded into the full 3n x 3n df/dv. The drag has no position
// derivatives: a block or pair with one stops the test.
Eigen::MatrixXd velocityJacobian(const ForceJacobian& jacobian, std::size_t n) {
    Eigen::MatrixXd dfdv = Eigen::MatrixXd::Zero(Eigen::Index(3 * n), Eigen::Index(3 * n));
    for (const ForceJacobian::Pair& pair : jacobian.pairs) {
        const Eigen::Index i = 3 * pair.i, j = 3 * pair.j;
        const Eigen::Matrix3d d = pair.dfdv.cast<double>();
        dfdv.block<3, 3>(i, j) += d;
        dfdv.block<3, 3>(j, i) += d;
        dfdv.block<3, 3>(i, i) -= d;
        dfdv.block<3, 3>(j, j) -= d;
        if (!pair.dfdx.isZero(0)) qFatal("a position derivative in a pair");
    }
    for (const ForceJacobian::Block& block : jacobian.blocks) {
        dfdv.block<3, 3>(3 * block.p, 3 * block.p) += block.dfdv.cast<double>();
        if (!block.dfdx.isZero(0)) qFatal("a position derivative in a block");
    }
    return dfdv;
}

Eigen::VectorXd forceVector(Force& force, Cloth& cloth) {
    evaluate(force, cloth);
    Eigen::VectorXd f(3 * cloth.particleCount());
    for (std::size_t p = 0; p < cloth.particleCount(); ++p)
        for (int a = 0; a < 3; ++a) f[Eigen::Index(3 * p + a)] = double(cloth.force[p][a]);
    return f;
}

}  // namespace

class TestAerodynamics : public QObject {
    Q_OBJECT
private slots:
    void parametersAreDeclared() {
        QVERIFY(test::plugins().originOf("aerodynamics").ends_with("weft_aerodynamics.so"));
        auto air = create<Force>("aerodynamics");
        const ParameterSet& params = air->params();
        for (const Parameter& p : params.all()) QVERIFY2(!p.spec.help.empty(), p.spec.name.c_str());
        QCOMPARE(params.getReal("density"), 1.225);
        QCOMPARE(params.getReal("drag_coefficient"), 1.0);
        QCOMPARE(params.getReal("lift_coefficient"), 0.0);
        QCOMPARE(params.getVec3("wind"), Vec3d(0, 0, 0));
        QCOMPARE(params.find("density")->spec.unit, std::string("kg/m³"));
        QCOMPARE(params.find("wind")->spec.unit, std::string("m/s"));
        QCOMPARE(params.find("turbulence_length")->spec.unit, std::string("m"));
        QCOMPARE(params.find("turbulence_time")->spec.unit, std::string("s"));
        QVERIFY(params.find("seed")->spec.type == ParamType::Int);
        for (const char* name : {"density", "drag_coefficient", "lift_coefficient"})
            QVERIFY_THROWS_EXCEPTION(ParameterError, air->params().set(name, -0.1));
        QVERIFY_THROWS_EXCEPTION(ParameterError,
                                 air->params().set("wind", Vec3d(std::nan(""), 0, 0)));
        QVERIFY_THROWS_EXCEPTION(ParameterError, air->params().set("turbulence_length", 0.0));
        QVERIFY(roleOf<Overlay>(*air));
        QVERIFY(roleOf<AirFlow>(*air));
    }

    // 1/2 rho C_d A v^2 = 0.5 * 1.225 * 1 * 1 * 10^2 = 61.25 N along the wind, for one cell of
    // two triangles as for 10 x 10 cells.
    void plateFacingTheWindFeelsHalfRhoCdAVSquared() {
        auto air = createAir();
        air->params().set("wind", Vec3d(0, 0, 10));
        for (int n : {2, 5, 11}) {
            const Vec3d f = heldPlateForce(*air, Vec3d::UnitZ(), n);
            qInfo("%d x %d vertices: F = (%.5f, %.5f, %.5f) N", n, n, f.x(), f.y(), f.z());
            QVERIFY(std::abs(f.z() - 61.25) < 61.25 * 1e-5);
            QVERIFY(std::abs(f.x()) + std::abs(f.y()) < 1e-4);
        }
        // Twice the density or C_d doubles it; twice the speed quadruples it.
        air->params().set("drag_coefficient", 2.0);
        QVERIFY(std::abs(heldPlateForce(*air, Vec3d::UnitZ()).z() - 122.5) < 1e-3);
        air->params().set("drag_coefficient", 1.0);
        air->params().set("wind", Vec3d(0, 0, 20));
        QVERIFY(std::abs(heldPlateForce(*air, Vec3d::UnitZ()).z() - 245.0) < 2e-3);
    }

    // A plate edge-on to the wind meets no air: no drag, and no lift either.
    void plateEdgeOnFeelsNothing() {
        auto air = createAir(1.0, 1.0);
        air->params().set("wind", Vec3d(0, 0, 10));
        const Vec3d f = heldPlateForce(*air, Vec3d::UnitX());
        QVERIFY2(f.norm() < 1e-5, qPrintable(QString::number(f.norm())));
        const Vec3d g = heldPlateForce(*air, Vec3d::UnitY());
        QVERIFY(g.norm() < 1e-5);
    }

    // At theta between the normal and the wind: drag 61.25 cos(theta) N along the wind and,
    // with C_l = 1, lift 61.25 cos(theta) sin(theta) N across it: 43.3103 N and 30.625 N at
    // 45 degrees, 53.0440 N and 26.5165 N at 30 degrees. The plate's normal leans downwind and
    // up, so the air meets its lower face, which it pushes up (as it does a kite): the lift is
    // +y. Turned the other way up (normal -n) the plate is the same plate and feels the same.
    void liftIsLargestAtFortyFiveDegrees() {
        auto air = createAir(1.0, 1.0);
        air->params().set("wind", Vec3d(0, 0, 10));
        for (double degrees : {45.0, 30.0, 60.0}) {
            const double c = std::cos(degrees * std::numbers::pi / 180),
                         s = std::sin(degrees * std::numbers::pi / 180);
            const Vec3d f = heldPlateForce(*air, tilted(degrees));
            const Vec3d back = heldPlateForce(*air, -tilted(degrees));
            qInfo("%.0f deg: drag %.4f N (%.4f), lift %.4f N (%.4f)", degrees, f.z(), 61.25 * c,
                  f.y(), 61.25 * c * s);
            QVERIFY(std::abs(f.z() - 61.25 * c) < 1e-3);
            QVERIFY(std::abs(f.y() - 61.25 * c * s) < 1e-3);
            QVERIFY(std::abs(f.x()) < 1e-4);
            QVERIFY((back - f).norm() < 1e-4);
        }
        // Lift alone (C_d = 0) at 45 degrees: exactly across the wind, 1/2 rho C_l A v^2 / 2.
        air->params().set("drag_coefficient", 0.0);
        const Vec3d lift = heldPlateForce(*air, tilted(45));
        QVERIFY(std::abs(lift.y() - 30.625) < 1e-3);
        QVERIFY(std::abs(lift.z()) < 1e-4);
        // Largest at 45 degrees among the angles of a sweep.
        double best = 0, bestAngle = 0;
        for (int degrees = 0; degrees <= 90; degrees += 5) {
            const double y = heldPlateForce(*air, tilted(degrees), 2).y();
            if (y > best) best = y, bestAngle = degrees;
        }
        QCOMPARE(bestAngle, 45.0);
        // C_l = 0, the default: no force across the wind.
        air->params().set("drag_coefficient", 1.0);
        air->params().set("lift_coefficient", 0.0);
        QVERIFY(std::abs(heldPlateForce(*air, tilted(45)).y()) < 1e-4);
    }

    // One triangle of area 1/2 m^2 facing a 10 m/s wind: 30.625 N, a third on each corner;
    // with one corner pinned that corner gets none and the others keep their third.
    void eachCornerTakesAThirdAndAPinnedOneNone() {
        auto air = createAir();
        air->params().set("wind", Vec3d(0, 0, 10));
        Cloth cloth;
        cloth.addParticle(Vec3(0, 0, 0), 0.1f);
        cloth.addParticle(Vec3(1, 0, 0), 0.2f);
        cloth.addParticle(Vec3(0, 1, 0), 0.3f);
        cloth.triangles.add(0, 1, 2);
        evaluate(*air, cloth);
        for (const Vec3& f : cloth.force)
            QVERIFY((f.cast<double>() - Vec3d(0, 0, 30.625 / 3)).norm() < 1e-5);
        cloth.pin(1);
        evaluate(*air, cloth);
        QCOMPARE(cloth.force[1], Vec3(Vec3::Zero()));
        QVERIFY((cloth.force[0].cast<double>() - Vec3d(0, 0, 30.625 / 3)).norm() < 1e-5);
        QVERIFY((cloth.force[2].cast<double>() - Vec3d(0, 0, 30.625 / 3)).norm() < 1e-5);
        // The corners' order (the normal's side) changes nothing: both faces catch the air.
        Cloth flipped = cloth;
        flipped.triangles.v[0] = {0, 2, 1};
        evaluate(*air, flipped);
        QCOMPARE(flipped.force, cloth.force);
    }

    // v_rel = v_tri - v_air = 0: a cloth carried by the air at the air's own speed is not
    // pushed, while the same cloth at rest is. The gust's velocity too, at the time asked.
    void clothMovingWithTheWindFeelsNothing() {
        auto air = createAir(1.2, 0.8);
        const Vec3d wind(8, -1, 2.5);  // exact in float
        air->params().set("wind", wind);
        Cloth cloth = plate(Vec3d(0.3, 0.5, 0.8), 9);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)  // crumple it a little
            cloth.x[p].y() += 0.05f * std::sin(float(p));
        for (Vec3& v : cloth.v) v = wind.cast<Real>();
        evaluate(*air, cloth);
        for (const Vec3& f : cloth.force) QCOMPARE(f, Vec3(Vec3::Zero()));
        Cloth still = cloth;
        for (Vec3& v : still.v) v.setZero();
        evaluate(*air, still);
        QVERIFY(totalForce(still).norm() > 10);

        air->params().set("gust_amplitude", 3.0);
        air->params().set("gust_frequency", 0.25);
        const double t = 1.0;  // sin(2 pi 0.25 1) = 1: the air moves at wind + 3 wind / |wind|
        const Vec3d gusty = wind * (1 + 3.0 / wind.norm());
        for (Vec3& v : cloth.v) v = gusty.cast<Real>();
        evaluate(*air, cloth, t);
        for (const Vec3& f : cloth.force) QVERIFY(f.norm() < 1e-5f);
    }

    // A flat sheet of m = 1 kg and A = 1 m^2 falling face-down through still air, C_d = 1:
    // m g = 1/2 rho C_d A v_t^2 at v_t = sqrt(2 m g / (rho C_d A)) = sqrt(2 * 9.81 / 1.225)
    // = 4.0021 m/s. It gets within 1 % by t = 1.1 s (v = v_t tanh(g t / v_t)); 3.5 s is
    // plenty, and takes it about 13 m down. The grid's 128 triangles sum to the same drag as
    // the one triangle.
    void sheetFallingFaceDownReachesItsTerminalVelocity_data() {
        QTest::addColumn<int>("sheet");
        QTest::addColumn<QString>("integrator");
        QTest::newRow("grid, xpbd") << int(Sheet::Grid) << "xpbd";
        QTest::newRow("grid, implicit_euler") << int(Sheet::Grid) << "implicit_euler";
        QTest::newRow("triangle, xpbd") << int(Sheet::Triangle) << "xpbd";
    }
    void sheetFallingFaceDownReachesItsTerminalVelocity() {
        QFETCH(int, sheet);
        QFETCH(QString, integrator);
        const double expected = std::sqrt(2 * 1.0 * kG / (kRho * 1.0 * 1.0));
        QVERIFY(std::abs(expected - 4.002) < 5e-4);
        const Vec3d v = fallAndMeasure(Sheet(sheet), 0, integrator.toStdString(), 3.5, 6.5);
        qInfo("v = (%.5f, %.5f, %.5f) m/s, v_t = %.5f m/s", v.x(), v.y(), v.z(), expected);
        QVERIFY(std::abs(-v.y() / expected - 1) < 0.01);
        QVERIFY(std::hypot(v.x(), v.z()) < 0.01 * expected);
    }

    // Tilted by 60 degrees about a horizontal axis, lift 0: the drag stays vertical and is
    // cos 60 = 1/2 of the face-down one, v_t = sqrt(2 m g / (rho C_d A cos 60)) = 5.6597 m/s,
    // within 1 % by 1.6 s; in 3.5 s it falls about 18 m.
    // A rigid sheet: a flexible one tilted in this air is unstable (its bending grows from
    // rounding errors by e every quarter second and it tumbles, as falling paper does), and
    // the law holds for the plate, not for the shape it folds into.
    void sheetTiltedBySixtyDegreesFallsFaster_data() {
        QTest::addColumn<QString>("integrator");
        QTest::newRow("xpbd") << "xpbd";
        QTest::newRow("implicit_euler") << "implicit_euler";
    }
    void sheetTiltedBySixtyDegreesFallsFaster() {
        QFETCH(QString, integrator);
        const double expected = std::sqrt(2 * 1.0 * kG / (kRho * 1.0 * 1.0 * 0.5));
        QVERIFY(std::abs(expected - 5.659) < 1e-3);
        const Vec3d v = fallAndMeasure(Sheet::Triangle, 60, integrator.toStdString(), 3.5, 8.8);
        qInfo("v = (%.5f, %.5f, %.5f) m/s, v_t = %.5f m/s", v.x(), v.y(), v.z(), expected);
        QVERIFY(std::abs(-v.y() / expected - 1) < 0.01);
        QVERIFY(std::hypot(v.x(), v.z()) < 0.01 * expected);
    }

    // df/dv against central differences of the force. Face-on, where the fixed-angle
    // derivative is the exact one, column by column (one corner pinned: its row takes no
    // force). At an angle, along v_rel itself, where it is exact too (the drag is homogeneous
    // of degree 2 in v_rel: df/dv v_rel = 2 f). Symmetric and negative semi-definite, as
    // conjugate gradients need; no position derivatives.
    void dragDerivativesMatchFiniteDifferences() {
        auto air = createAir(1.3, 0.0);
        const double h = 1e-3;
        {
            air->params().set("wind", Vec3d(0, 0, 2));
            Cloth cloth = plate(Vec3d::UnitZ(), 3);
            cloth.pin(0);
            // Every triangle's mean velocity, the pinned corner's zero included, is along z.
            for (std::size_t p = 1; p < cloth.particleCount(); ++p) cloth.v[p] = Vec3(0, 0, -2.5f);
            ForceJacobian jacobian;
            QVERIFY(air->addJacobians(StepContext{}, cloth, jacobian));
            const std::size_t n = cloth.particleCount();
            const Eigen::MatrixXd dfdv = velocityJacobian(jacobian, n);
            QVERIFY((dfdv - dfdv.transpose()).norm() < 1e-6 * dfdv.norm());
            const Eigen::Index free = Eigen::Index(3 * (n - 1));
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
                dfdv.bottomRightCorner(free, free));
            QVERIFY(eigen.eigenvalues().maxCoeff() < 1e-6 * dfdv.norm());
            QVERIFY(eigen.eigenvalues().minCoeff() < -1e-3);
            double worst = 0;
            for (std::size_t p = 1; p < n; ++p)
                for (int a = 0; a < 3; ++a) {
                    Cloth plus = cloth, minus = cloth;
                    plus.v[p][a] += Real(h);
                    minus.v[p][a] -= Real(h);
                    const Eigen::VectorXd column =
                        (forceVector(*air, plus) - forceVector(*air, minus)) / (2 * h);
                    const Eigen::Index c = Eigen::Index(3 * p + a);
                    worst = std::max(worst, (column.tail(free) - dfdv.col(c).tail(free)).norm());
                }
            qInfo("face-on: largest column error %.3g, |df/dv| = %.3g", worst, dfdv.norm());
            QVERIFY(worst < 1e-3 * dfdv.norm());
        }
        {
            const Vec3d wind(0.5, -0.25, 2);
            air->params().set("wind", wind);
            Cloth cloth = plate(Vec3d(0.4, 0.3, 0.85), 3);
            const Vec3 v(1.5f, 2.0f, -3.0f);
            for (Vec3& u : cloth.v) u = v;
            ForceJacobian jacobian;
            QVERIFY(air->addJacobians(StepContext{}, cloth, jacobian));
            const std::size_t n = cloth.particleCount();
            const Eigen::MatrixXd dfdv = velocityJacobian(jacobian, n);
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dfdv);
            QVERIFY(eigen.eigenvalues().maxCoeff() < 1e-6 * dfdv.norm());
            const Vec3d relative = v.cast<double>() - wind;
            Eigen::VectorXd along(Eigen::Index(3 * n));
            Cloth plus = cloth, minus = cloth;
            for (std::size_t p = 0; p < n; ++p) {
                along.segment<3>(Eigen::Index(3 * p)) = relative;
                plus.v[p] = (cloth.v[p].cast<double>() + h * relative).cast<Real>();
                minus.v[p] = (cloth.v[p].cast<double>() - h * relative).cast<Real>();
            }
            const Eigen::VectorXd difference =
                (forceVector(*air, plus) - forceVector(*air, minus)) / (2 * h);
            const Eigen::VectorXd twiceForce = 2 * forceVector(*air, cloth);
            const Eigen::VectorXd mine = dfdv * along;
            qInfo("oblique, along v_rel: finite difference %.5f, J v_rel %.5f, 2 |f| %.5f",
                  difference.norm(), mine.norm(), twiceForce.norm());
            QVERIFY((difference - mine).norm() < 1e-3 * mine.norm());
            QVERIFY((twiceForce - mine).norm() < 1e-4 * mine.norm());
        }
    }

    // The default cloth (32 x 32, 2 m, 1 kg, the default springs) held at its top corners on
    // xpbd at 60 Hz with 10 substeps, in winds up to 30 m/s face-on with lift and turbulence:
    // it stays finite and in one piece, is blown downwind and flaps there, and its kinetic
    // energy stays below that of the whole cloth moving at the wind's speed, 1/2 M w^2, at
    // every step (an instability grows without bound). Its corners whip faster than the wind,
    // as a flag's do, but not by more than three times.
    void xpbdStaysStableUpToThirtyMetresPerSecond_data() {
        QTest::addColumn<double>("speed");
        QTest::newRow("10 m/s") << 10.0;
        QTest::newRow("30 m/s") << 30.0;
    }
    void xpbdStaysStableUpToThirtyMetresPerSecond() {
        QFETCH(double, speed);
        Scene scene;
        scene.cloth.grid = GridSpec{};
        scene.integrator = create<Integrator>("xpbd");
        scene.integrator->params().set("dt", 1.0 / 60);
        scene.integrator->params().set("substeps", std::int64_t(10));
        scene.forces.push_back(create<Force>("springs"));
        scene.forces.push_back(create<Force>("gravity"));
        auto air = createAir(1.0, 1.0);
        air->params().set("wind", Vec3d(0, 0, speed));
        air->params().set("turbulence", 0.2);
        scene.forces.push_back(air);
        auto pins = create<Constraint>("pins");
        pins->params().set("select", std::string("top_corners"));
        scene.constraints.push_back(pins);
        Simulation simulation(scene);
        double fastest = 0, mostEnergy = 0;
        try {
            for (int s = 0; s < 300; ++s) {  // 5 s
                simulation.step();
                for (const Vec3& v : simulation.cloth().v)
                    fastest = std::max(fastest, double(v.norm()));
                mostEnergy = std::max(mostEnergy, measure(simulation.cloth()).kineticEnergy);
            }
        } catch (const SimulationError& e) {
            QFAIL(e.what());
        }
        const Cloth& cloth = simulation.cloth();
        std::string where;
        QVERIFY2(isFinite(cloth, &where), where.c_str());
        const ClothStats stats = measure(cloth);
        double meanZ = 0;
        for (const Vec3& x : cloth.x) meanZ += double(x.z()) / double(cloth.particleCount());
        qInfo("%.0f m/s: fastest particle %.2f m/s, most kinetic energy %.2f J (1/2 M w^2 = "
              "%.0f J), max strain %.3f, mean z %.3f m",
              speed, fastest, mostEnergy, 0.5 * speed * speed, stats.maxStrain, meanZ);
        QVERIFY(mostEnergy < 0.5 * 1.0 * speed * speed);
        QVERIFY(fastest < 3 * speed);
        QVERIFY(stats.maxStrain < 1.0);
        QVERIFY(meanZ > 0.2);
    }

    // A light free sheet (10 g, 1 m^2, no springs, no gravity) caught face-on by a 30 m/s
    // wind: the drag's rate, rho A |v_rel| / m ~ 3700 1/s at the start, is 60 times what a
    // step of 1/60 s can carry explicitly. semi_implicit_euler overshoots and diverges;
    // implicit_euler, with the drag's derivatives, brings the sheet up to the wind's speed.
    void implicitEulerCarriesWhatAnExplicitStepCannot() {
        const auto run = [](const std::string& integrator, double* lag) {
            Scene scene;
            GridSpec grid;
            grid.rows = grid.cols = 5;
            grid.width = grid.height = 1.0;
            grid.plane = GridSpec::Plane::XY;
            scene.cloth.grid = grid;
            scene.cloth.mass.value = 0.01;
            scene.cloth.structural.enabled = scene.cloth.shear.enabled = scene.cloth.bend.enabled =
                false;
            scene.integrator = create<Integrator>(integrator);
            scene.integrator->params().set("dt", 1.0 / 60);
            if (integrator == "semi_implicit_euler")
                scene.integrator->params().set("viscosity", 1.0);
            auto air = createAir();
            air->params().set("wind", Vec3d(0, 0, 30));
            scene.forces.push_back(air);
            Simulation simulation(scene);
            try {
                for (int s = 0; s < 60; ++s) simulation.step();
            } catch (const SimulationError&) {
                return false;
            }
            *lag = std::abs(30 - meanVelocity(simulation.cloth()).z());
            return std::isfinite(*lag);
        };
        double implicitLag = 0, explicitLag = 0;
        QVERIFY(run("implicit_euler", &implicitLag));
        qInfo("implicit_euler: 1 s after the gust the sheet lags the wind by %.4f m/s",
              implicitLag);
        // The exact sheet, dv/dt = rho A (30 - v)^2 / (2 m), lags by 2 m / (rho A t) = 0.0163
        // m/s after 1 s; backward Euler damps more, never less.
        QVERIFY(implicitLag < 0.5);
        const bool explicitFinite = run("semi_implicit_euler", &explicitLag);
        qInfo("semi_implicit_euler: %s, lag %.3g m/s", explicitFinite ? "finite" : "diverged",
              explicitLag);
        QVERIFY(!explicitFinite || explicitLag > 10);
    }

    // The overlay: arrows on a lattice around the cloth, each along the air's velocity at its
    // middle; none in still air.
    void overlayDrawsTheAirsArrows() {
        auto air = createAir();
        const Overlay* overlay = roleOf<Overlay>(*air);
        const AirFlow* flow = roleOf<AirFlow>(*air);
        QVERIFY(overlay && flow);
        Cloth cloth = plate(Vec3d::UnitZ(), 5);
        OverlayShapes none;
        overlay->addOverlay(cloth, none);
        QVERIFY(none.empty());
        air->params().set("wind", Vec3d(6, 0, 2));
        air->params().set("turbulence", 0.3);
        air->attach(cloth);
        OverlayShapes shapes;
        overlay->addOverlay(cloth, shapes);
        qInfo("%zu arrows", shapes.arrows.size());
        QVERIFY(shapes.arrows.size() >= 8);
        for (const auto& arrow : shapes.arrows) {
            const Vec3d middle = 0.5 * (arrow.from + arrow.to).cast<double>();
            const Vec3d along = (arrow.to - arrow.from).cast<double>();
            const Vec3d u = flow->airVelocity(middle, 0);
            QVERIFY(along.norm() > 0);
            QVERIFY(along.normalized().dot(u.normalized()) > 0.999);
        }
    }
};

QTEST_GUILESS_MAIN(TestAerodynamics)
#include "test_aerodynamics.moc"
