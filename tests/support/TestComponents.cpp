#include "TestComponents.h"

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Integrator.h>

#include <cmath>

namespace weft::test {

namespace {

enum class Mode { Calm, Gusty, Wild };

// The parameter of every type that each test component declares.
struct EveryType {
    bool flag = false;
    int count = 0;
    double strength = 0;
    Vec3d direction;
    Mode mode = Mode::Calm;
    std::string label;
    std::string dataFile;
    IntList indices;

    void declare(ParameterSet& params) {
        params.boolean("flag", flag, false).help("A switch.");
        params.integer("count", count, 3).range(0, 10).help("A count.");
        params.real("strength", strength, 1.5).range(0, 100).unit("N").help("A magnitude.");
        params.vec3("direction", direction, Vec3d(0, 0, 1)).help("A direction.");
        params.enumeration("mode", mode, {"calm", "gusty", "wild"}, Mode::Calm).help("A choice.");
        params.string("label", label, "none").help("A text.");
        params.file("data_file", dataFile, "").filter("Data (*.txt)").help("A file.");
        params.intList("indices", indices, {}).min(0).help("Vertex indices.");
    }
};

Action kickAction(ParameterSet& params) {
    ParamSpec amount;
    amount.name = "amount";
    amount.type = ParamType::Real;
    amount.defaultValue = 1.0;
    amount.min = 0;
    amount.max = 10;
    return {"kick",
            "Adds the amount to strength.",
            {amount},
            [&params](ActionContext&, const ActionArgs& args) {
                params.set("strength",
                           params.getReal("strength") + std::get<double>(args.at("amount")));
            }};
}

// Adds strength * direction to every particle.
class TestForce : public Force {
public:
    TestForce() {
        values_.declare(params());
        addAction(kickAction(params()));
    }
    void addForces(const StepContext&, Cloth& cloth) override {
        const Vec3 f = (values_.strength * values_.direction).cast<Real>();
        for (Vec3& force : cloth.force) force += f;
    }

private:
    EveryType values_;
};

// Explicit Euler.
class TestIntegrator : public Integrator {
public:
    TestIntegrator() : Integrator(1e-3, 0.1) {
        values_.declare(params());
        addAction(kickAction(params()));
    }
    void step(const StepContext& context, Cloth& cloth) override {
        context.computeForces(cloth);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            if (cloth.invMass[p] == 0) continue;
            const Vec3 a = cloth.force[p] * cloth.invMass[p] + cloth.acceleration;
            cloth.x[p] += context.dt * cloth.v[p];
            cloth.v[p] += context.dt * a;
        }
    }

private:
    EveryType values_;
};

// The half-space y < -strength.
class TestCollider : public Collider {
public:
    TestCollider() {
        values_.declare(params());
        addAction(kickAction(params()));
    }
    void resolve(const StepContext&, Cloth& cloth) override {
        for (Vec3& x : cloth.x) x.y() = std::max(x.y(), Real(-values_.strength));
    }
    Real signedDistance(const Vec3& p) const override { return p.y() + Real(values_.strength); }

private:
    EveryType values_;
};

// Pins the listed indices.
class TestConstraint : public Constraint {
public:
    TestConstraint() {
        values_.declare(params());
        addAction(kickAction(params()));
    }
    void attach(Cloth& cloth) override {
        for (std::int64_t p : values_.indices) {
            if (p >= static_cast<std::int64_t>(cloth.particleCount()))
                throw ParameterError(name() + ".indices: vertex " + std::to_string(p) +
                                     " is not in the cloth");
            cloth.pin(static_cast<Index>(p));
        }
    }

private:
    EveryType values_;
};

// The seed's semi-implicit Euler: v' = (v + dt a) * viscosity, x' = x + dt v'.
class SemiImplicitEuler : public Integrator {
public:
    SemiImplicitEuler() : Integrator(1e-3, 0.1) {
        params().real("viscosity", viscosity_, 1.0).range(0, 1).help("Velocity kept per step.");
    }
    void step(const StepContext& context, Cloth& cloth) override {
        context.computeForces(cloth);
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            if (cloth.invMass[p] == 0) continue;
            const Vec3 a = cloth.force[p] * cloth.invMass[p] + cloth.acceleration;
            cloth.v[p] = (cloth.v[p] + context.dt * a) * Real(viscosity_);
            cloth.x[p] += context.dt * cloth.v[p];
        }
    }

private:
    double viscosity_ = 1;
};

// Hooke's law with damping along each spring.
class Springs : public Force {
public:
    void addForces(const StepContext&, Cloth& cloth) override {
        const SpringArrays& s = cloth.springs;
        for (std::size_t k = 0; k < s.size(); ++k) {
            const Vec3 delta = cloth.x[s.j[k]] - cloth.x[s.i[k]];
            const Real length = delta.norm();
            if (length == 0) continue;
            const Vec3 d = delta / length;
            const Real relative = (cloth.v[s.j[k]] - cloth.v[s.i[k]]).dot(d);
            const Vec3 f =
                (s.stiffness[k] * (length - s.restLength[k]) + s.damping[k] * relative) * d;
            cloth.force[s.i[k]] += f;
            cloth.force[s.j[k]] -= f;
        }
    }
};

class Gravity : public Force {
public:
    Gravity() { params().vec3("g", g_, Vec3d(0, -9.81, 0)).unit("m/s²"); }
    void addForces(const StepContext&, Cloth& cloth) override {
        cloth.acceleration += g_.cast<Real>();
    }

private:
    Vec3d g_;
};

class Wind : public Force {
public:
    Wind() { params().vec3("force", force_, Vec3d(0, 0, 0)).unit("N"); }
    void addForces(const StepContext&, Cloth& cloth) override {
        for (Vec3& f : cloth.force) f += force_.cast<Real>();
    }

private:
    Vec3d force_;
};

// The seed's ground: a particle on or below the plane stops.
class Plane : public Collider {
public:
    Plane() {
        params().vec3("point", point_, Vec3d(0, -10, 0)).unit("m");
        params().vec3("normal", normal_, Vec3d(0, 1, 0));
    }
    void resolve(const StepContext&, Cloth& cloth) override {
        for (std::size_t p = 0; p < cloth.particleCount(); ++p)
            if (signedDistance(cloth.x[p]) <= 0) cloth.v[p].setZero();
    }
    Real signedDistance(const Vec3& p) const override {
        return Real((p.cast<double>() - point_).dot(normal_.normalized()));
    }

private:
    Vec3d point_, normal_;
};

// The seed's sphere: a particle inside is put back on the surface and stopped.
class Sphere : public Collider {
public:
    Sphere() {
        params().vec3("center", center_, Vec3d(0, 0, 0)).unit("m");
        params().real("radius", radius_, 1.0).min(1e-9).unit("m");
    }
    void resolve(const StepContext&, Cloth& cloth) override {
        const Vec3 c = center_.cast<Real>();
        for (std::size_t p = 0; p < cloth.particleCount(); ++p) {
            const Vec3 out = cloth.x[p] - c;
            const Real distance = out.norm();
            if (distance >= Real(radius_) || distance == 0) continue;
            cloth.x[p] = c + out * (Real(radius_) / distance);
            cloth.v[p].setZero();
        }
    }
    Real signedDistance(const Vec3& p) const override {
        return Real((p.cast<double>() - center_).norm() - radius_);
    }

private:
    Vec3d center_;
    double radius_ = 1;
};

class Pins : public Constraint {
public:
    Pins() {
        params().intList("vertices", vertices_, {}).min(0);
        addAction({"release",
                   "Gives the pinned vertices their mass back.",
                   {},
                   [this](ActionContext& context, const ActionArgs&) {
                       for (std::int64_t p : vertices_) context.cloth.unpin(static_cast<Index>(p));
                   }});
    }
    void attach(Cloth& cloth) override {
        for (std::int64_t p : vertices_) {
            if (p >= static_cast<std::int64_t>(cloth.particleCount()))
                throw ParameterError(name() + ".vertices: vertex " + std::to_string(p) +
                                     " is not in the cloth");
            cloth.pin(static_cast<Index>(p));
        }
    }

private:
    IntList vertices_;
};

template <class T>
void addBuiltin(Registry& registry, const std::string& type, const std::string& description) {
    ComponentInfo info;
    info.type = type;
    info.kind = T().kind();
    info.description = description;
    info.create = [] { return std::unique_ptr<Component>(new T()); };
    registry.addBuiltin(std::move(info), "test components");
}

}  // namespace

void addTestComponents(Registry& registry) {
    addBuiltin<TestForce>(registry, "test_force", "A force with a parameter of every type.");
    addBuiltin<TestIntegrator>(registry, "test_integrator",
                               "An integrator with a parameter of every type.");
    addBuiltin<TestCollider>(registry, "test_collider",
                             "A collider with a parameter of every type.");
    addBuiltin<TestConstraint>(registry, "test_constraint",
                               "A constraint with a parameter of every type.");
}

void addStandardStandIns(Registry& registry) {
    addBuiltin<SemiImplicitEuler>(registry, "semi_implicit_euler", "Stand-in semi-implicit Euler.");
    addBuiltin<Springs>(registry, "springs", "Stand-in spring forces.");
    addBuiltin<Gravity>(registry, "gravity", "Stand-in gravity.");
    addBuiltin<Wind>(registry, "wind", "Stand-in wind.");
    addBuiltin<Plane>(registry, "plane", "Stand-in plane collider.");
    addBuiltin<Sphere>(registry, "sphere", "Stand-in sphere collider.");
    addBuiltin<Pins>(registry, "pins", "Stand-in pins.");
}

}  // namespace weft::test
