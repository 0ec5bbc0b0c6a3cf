// One step order for every integrator: the constraints' project() and the colliders'
// resolve() run once per substep, after the integrator, unless the integrator ran them
// itself through the step context (xpbd, inside its iterations); either way through the
// same guards, so a failure is blamed on the component that failed, never on the solver
// that called it.

#include "BuiltinType.h"
#include "TestSupport.h"

#include <weft/Registry.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>

#include <QtTest>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace weft;

namespace {

// What the counting components saw, in order: "project" and "resolve".
std::vector<std::string>& calls() {
    static std::vector<std::string> list;
    return list;
}

class CountingConstraint : public Constraint {
public:
    void project(const StepContext&, Cloth&) override { calls().push_back("project"); }
};

class CountingCollider : public Collider {
public:
    void resolve(const StepContext&, Cloth&) override { calls().push_back("resolve"); }
    Real signedDistance(const Vec3&) const override { return 1; }
};

// Throws from project() at step 1.
class ThrowingConstraint : public Constraint {
public:
    void project(const StepContext& context, Cloth&) override {
        if (context.step == 1) throw std::runtime_error("lost its grip");
    }
};

// Semi-implicit Euler that runs the colliders itself, and only them.
class CollidingIntegrator : public Integrator {
public:
    CollidingIntegrator() : Integrator(0.01, 1.0) {}
    void step(const StepContext& context, Cloth& cloth) override {
        context.computeForces(cloth);
        context.resolveCollisions(cloth);
        calls().push_back("integrate");
    }
};

Registry& registry() {
    static const std::unique_ptr<Registry> instance = [] {
        auto r = test::standardRegistry();
        test::addBuiltinType<CountingConstraint>(*r, "counting_constraint", "step order test");
        test::addBuiltinType<CountingCollider>(*r, "counting_collider", "step order test");
        test::addBuiltinType<ThrowingConstraint>(*r, "throwing_constraint", "step order test");
        test::addBuiltinType<CollidingIntegrator>(*r, "colliding_integrator", "step order test");
        return r;
    }();
    return *instance;
}

const char* const kCloth = "cloth:\n  grid: {rows: 3, cols: 3, width: 1, height: 1}\n";

std::vector<std::string> callsOfOneStep(const std::string& integrator) {
    Scene scene = parseScene(std::string("weft: 1\n") + kCloth + "integrator: " + integrator +
                                 "\nconstraints:\n  - {type: counting_constraint}\n"
                                 "colliders:\n  - {type: counting_collider}\n",
                             "order.yaml", registry());
    Simulation simulation(scene);
    calls().clear();
    simulation.step();
    return calls();
}

}  // namespace

class TestStepOrder : public QObject {
    Q_OBJECT
private slots:
    // Three substeps: constraints then colliders after each, three times.
    void theSimulationRunsConstraintsThenCollidersAfterEachSubstep() {
        const std::vector<std::string> expected{"project", "resolve", "project",
                                                "resolve", "project", "resolve"};
        QCOMPARE(callsOfOneStep("{type: semi_implicit_euler, dt: 0.003, substeps: 3}"), expected);
    }

    // xpbd projects the constraints in each of its iterations and resolves the collisions
    // once at the end of each substep: 2 substeps of 3 iterations, and nothing run twice.
    void aSolverThatRunsThemItselfIsNotFollowedByThemAgain() {
        const std::vector<std::string> substep{"project", "project", "project", "resolve"};
        std::vector<std::string> expected = substep;
        expected.insert(expected.end(), substep.begin(), substep.end());
        QCOMPARE(callsOfOneStep("{type: xpbd, dt: 0.01, substeps: 2, iterations: 3}"), expected);
    }

    // An integrator that ran only the colliders gets the constraints run after it.
    void whatTheIntegratorLeftOutRunsAfterIt() {
        const std::vector<std::string> expected{"resolve", "integrate", "project"};
        QCOMPARE(callsOfOneStep("{type: colliding_integrator}"), expected);
    }

    // A constraint that throws inside xpbd's iterations is named, not xpbd.
    void aFailureInsideASolverNamesTheComponent() {
        Scene scene = parseScene(std::string("weft: 1\n") + kCloth +
                                     "integrator: {type: xpbd, dt: 0.01, substeps: 2}\n"
                                     "constraints:\n  - {type: throwing_constraint, name: grip}\n",
                                 "order.yaml", registry());
        Simulation simulation(scene);
        simulation.step();
        try {
            simulation.step();
            QFAIL("the constraint's exception was lost");
        } catch (const SimulationError& e) {
            QCOMPARE(QString(e.what()),
                     QString("step 1 (t = 0.01 s): constraint grip (throwing_constraint) threw in "
                             "project: lost its grip"));
            QCOMPARE(e.componentType(), std::string("throwing_constraint"));
        }
    }
};

QTEST_GUILESS_MAIN(TestStepOrder)
#include "test_step_order.moc"
