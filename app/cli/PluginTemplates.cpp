// The texts of `weft new-plugin`. Placeholders: {{name}} (the plugin and type name),
// {{Class}} (its class), {{kind}} (force, integrator, ...). The generated code keeps the
// project's own style, so that it reads like the standard plugins it sits beside.

#include "PluginTemplates.h"

namespace weft::cli {

namespace {

const char* kCMakeLists =
    R"weft(
# The {{name}} plugin for Weft: one {{kind}} and its test. Against an installed Weft:
#     cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<weft prefix>
#     cmake --build build && ctest --test-dir build
#     weft plugins --plugin-dir build/plugins
# `cmake --install build --prefix <weft prefix>` puts it beside Weft's standard plugins,
# where weft and weft-editor find it without --plugin-dir.
cmake_minimum_required(VERSION 3.24)
project({{name}} VERSION 0.1.0 LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Weft REQUIRED)
# weft_{{name}}.so in build/plugins, installed into lib/weft/plugins.
weft_add_plugin({{name}} {{Class}}.cpp Plugin.cpp)

enable_testing()
find_package(Qt6 REQUIRED COMPONENTS Core Test)
add_executable(test_{{name}} tests/test_{{name}}.cpp)
target_link_libraries(test_{{name}} PRIVATE weft::weft Qt6::Core Qt6::Test)
set_target_properties(test_{{name}} PROPERTIES AUTOMOC ON)
# The test loads the plugin file itself, as weft does, found relative to the test program:
# the compile command names no folder of this build.
set(test_dir $<TARGET_FILE_DIR:test_{{name}}>)
target_compile_definitions(test_{{name}} PRIVATE
  PLUGIN_FILE="$<PATH:RELATIVE_PATH,$<TARGET_FILE:{{name}}>,${test_dir}>")
add_dependencies(test_{{name}} {{name}})
add_test(NAME {{name}} COMMAND test_{{name}})
)weft";

const char* kPlugin =
    R"weft(
// The {{name}} plugin. The registration function declares every component type of the
// plugin; WEFT_PLUGIN writes the entry point that weft looks for, with the ABI version and
// the build key (Weft version, compiler, standard library) of this compilation.

#include "{{Class}}.h"

#include <weft/PluginApi.h>

namespace {

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<{{name}}_plugin::{{Class}}>("{{name}}", "{{description}}");
}

}  // namespace

WEFT_PLUGIN("{{name}}", "0.1.0", "{{description}}", registerComponents)
)weft";

// ---------------------------------------------------------------------------------- force

const char* kForceHeader =
    R"weft(
#pragma once
// {{name}}: the same force on every free particle, whatever its mass (as the seed's wind).

#include <weft/Force.h>

namespace {{name}}_plugin {

class {{Class}} final : public weft::Force {
public:
    {{Class}}();

    void addForces(const weft::StepContext& context, weft::Cloth& cloth) override;

private:
    weft::Vec3d force_;
};

}  // namespace {{name}}_plugin
)weft";

const char* kForceSource =
    R"weft(
#include "{{Class}}.h"

#include <weft/Cloth.h>

namespace {{name}}_plugin {

{{Class}}::{{Class}}() {
    // Declared once: YAML, --set, `weft plugins` and the editor's panel all use it.
    params().vec3("force", force_, weft::Vec3d(0, 0, 0.001)).unit("N").group("{{Class}}")
        .help("Force added to every free particle.");
}

void {{Class}}::addForces(const weft::StepContext&, weft::Cloth& cloth) {
    const weft::Vec3 f = force_.cast<weft::Real>();
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p)
        if (cloth.invMass[p] > weft::Real(0)) cloth.force[p] += f;  // pinned: never moved
}

}  // namespace {{name}}_plugin
)weft";

const char* kForceTest =
    R"weft(
// The {{name}} plugin, loaded from its file as weft loads it: force (1, 2, 3) N reaches
// every free particle whatever its mass, and no pinned one.

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QtTest>

class Test{{Class}} : public QObject {
    Q_OBJECT
    weft::Registry registry_;

private slots:
    void initTestCase() {
        const QString file = QDir(QCoreApplication::applicationDirPath()).filePath(PLUGIN_FILE);
        const weft::PluginFileInfo& info = registry_.loadFile(file.toStdString());
        QVERIFY2(info.status == weft::PluginStatus::Loaded, info.message.c_str());
        QCOMPARE(info.types, (std::vector<std::string>{"{{name}}"}));
    }

    void addsTheForceToFreeParticles() {
        auto force = std::dynamic_pointer_cast<weft::Force>(
            registry_.create("{{name}}", weft::ComponentKind::Force));
        QVERIFY(force);
        force->params().set("force", weft::Vec3d(1, 2, 3));
        weft::Cloth cloth;
        cloth.addParticle(weft::Vec3(0, 0, 0), 0.5f);
        cloth.addParticle(weft::Vec3(1, 0, 0), 2.0f);
        cloth.pin(cloth.addParticle(weft::Vec3(2, 0, 0), 1.0f));
        weft::Force* forces[] = {force.get()};
        weft::StepContext context;
        context.forces = forces;
        context.computeForces(cloth);
        QCOMPARE(cloth.force[0], weft::Vec3(1, 2, 3));
        QCOMPARE(cloth.force[1], weft::Vec3(1, 2, 3));
        QCOMPARE(cloth.force[2], weft::Vec3(0, 0, 0));
    }
};

QTEST_GUILESS_MAIN(Test{{Class}})
#include "test_{{name}}.moc"
)weft";

// ----------------------------------------------------------------------------- integrator

const char* kIntegratorHeader =
    R"weft(
#pragma once
// {{name}}: explicit (forward) Euler, x(t + dt) = x + dt v, v(t + dt) = v + dt a, with
// a = f / m plus the cloth's uniform acceleration. Simple, and stable only for small steps.

#include <weft/Integrator.h>

namespace {{name}}_plugin {

class {{Class}} final : public weft::Integrator {
public:
    {{Class}}();

    void step(const weft::StepContext& context, weft::Cloth& cloth) override;
};

}  // namespace {{name}}_plugin
)weft";

const char* kIntegratorSource =
    R"weft(
#include "{{Class}}.h"

#include <weft/Cloth.h>

namespace {{name}}_plugin {

// The base declares dt (here 0.1 ms by default, at most 0.1 s) and substeps.
{{Class}}::{{Class}}() : weft::Integrator(1e-4, 0.1) {}

void {{Class}}::step(const weft::StepContext& context, weft::Cloth& cloth) {
    context.computeForces(cloth);  // cloth.force and cloth.acceleration, from every force
    const weft::Real dt = context.dt;
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p) {
        if (cloth.invMass[p] == weft::Real(0)) continue;  // pinned
        const weft::Vec3 a = cloth.force[p] * cloth.invMass[p] + cloth.acceleration;
        cloth.x[p] += dt * cloth.v[p];
        cloth.v[p] += dt * a;
    }
}

}  // namespace {{name}}_plugin
)weft";

const char* kIntegratorTest =
    R"weft(
// The {{name}} plugin, loaded from its file as weft loads it: under a uniform acceleration
// g from rest, explicit Euler gives v_n = n dt g and x_n = dt² g n (n - 1) / 2 after n steps
// (dt = 0.01 s, g = -10 m/s², n = 100: v = -10 m/s, x = -4.95 m); a pinned particle stays.

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/Integrator.h>
#include <weft/Registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QtTest>
#include <cmath>

namespace {

// A uniform acceleration, written into the cloth as gravity is.
class Fall final : public weft::Force {
public:
    void addForces(const weft::StepContext&, weft::Cloth& cloth) override {
        cloth.acceleration += weft::Vec3(0, -10, 0);
    }
};

}  // namespace

class Test{{Class}} : public QObject {
    Q_OBJECT
    weft::Registry registry_;

private slots:
    void initTestCase() {
        const QString file = QDir(QCoreApplication::applicationDirPath()).filePath(PLUGIN_FILE);
        const weft::PluginFileInfo& info = registry_.loadFile(file.toStdString());
        QVERIFY2(info.status == weft::PluginStatus::Loaded, info.message.c_str());
        QCOMPARE(info.types, (std::vector<std::string>{"{{name}}"}));
    }

    void freeFallByHand() {
        auto integrator = std::dynamic_pointer_cast<weft::Integrator>(
            registry_.create("{{name}}", weft::ComponentKind::Integrator));
        QVERIFY(integrator);
        integrator->params().set("dt", 0.01);
        weft::Cloth cloth;
        cloth.addParticle(weft::Vec3(0, 0, 0), 1.0f);
        cloth.pin(cloth.addParticle(weft::Vec3(1, 0, 0), 1.0f));
        Fall fall;
        weft::Force* forces[] = {&fall};
        weft::StepContext context;
        context.dt = weft::Real(integrator->timeStep());
        context.forces = forces;
        for (int n = 0; n < 100; ++n) integrator->step(context, cloth);
        QVERIFY(std::abs(cloth.v[0].y() - (-10.0f)) < 1e-4f);
        QVERIFY(std::abs(cloth.x[0].y() - (-4.95f)) < 1e-4f);
        QCOMPARE(cloth.x[1], weft::Vec3(1, 0, 0));
    }
};

QTEST_GUILESS_MAIN(Test{{Class}})
#include "test_{{name}}.moc"
)weft";

// ------------------------------------------------------------------------------- collider

const char* kColliderHeader =
    R"weft(
#pragma once
// {{name}}: a floor at y = height, solid below. A particle below it is put back on it and
// loses the velocity that takes it down (an inelastic contact without friction). It takes
// the Drawable role: the editor draws it as ground.

#include <weft/Collider.h>
#include <weft/Drawable.h>

namespace {{name}}_plugin {

class {{Class}} final : public weft::Collider, public weft::Drawable {
public:
    {{Class}}();

    void resolve(const weft::StepContext& context, weft::Cloth& cloth) override;
    weft::Real signedDistance(const weft::Vec3& p) const override;
    // What the editor draws; a new mesh whenever a parameter changed.
    std::uint64_t renderRevision() const override { return params().revision(); }
    weft::RenderMesh renderMesh() const override;

private:
    double height_ = 0;
};

}  // namespace {{name}}_plugin
)weft";

const char* kColliderSource =
    R"weft(
#include "{{Class}}.h"

#include <weft/Cloth.h>

namespace {{name}}_plugin {

{{Class}}::{{Class}}() {
    params().real("height", height_, 0.0).range(-1e4, 1e4).unit("m").group("{{Class}}")
        .help("Height of the floor; below it is solid.");
}

void {{Class}}::resolve(const weft::StepContext&, weft::Cloth& cloth) {
    const weft::Real h = static_cast<weft::Real>(height_);
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p) {
        if (cloth.invMass[p] == weft::Real(0) || cloth.x[p].y() >= h) continue;
        cloth.x[p].y() = h;
        if (cloth.v[p].y() < 0) cloth.v[p].y() = 0;
    }
}

weft::Real {{Class}}::signedDistance(const weft::Vec3& p) const {
    return p.y() - static_cast<weft::Real>(height_);
}

weft::RenderMesh {{Class}}::renderMesh() const {
    return weft::planeRenderMesh(weft::Vec3(0, static_cast<weft::Real>(height_), 0),
                                 weft::Vec3::UnitY(), 1000);
}

}  // namespace {{name}}_plugin
)weft";

const char* kColliderTest =
    R"weft(
// The {{name}} plugin, loaded from its file as weft loads it: with the floor at y = 1, a
// particle at y = 0.8 falling at (1, -2, 0) m/s goes to y = 1 and keeps (1, 0, 0); one
// below it but rising keeps its velocity; one above, or pinned, is not touched.

#include <weft/Cloth.h>
#include <weft/Collider.h>
#include <weft/Registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QtTest>

class Test{{Class}} : public QObject {
    Q_OBJECT
    weft::Registry registry_;

private slots:
    void initTestCase() {
        const QString file = QDir(QCoreApplication::applicationDirPath()).filePath(PLUGIN_FILE);
        const weft::PluginFileInfo& info = registry_.loadFile(file.toStdString());
        QVERIFY2(info.status == weft::PluginStatus::Loaded, info.message.c_str());
        QCOMPARE(info.types, (std::vector<std::string>{"{{name}}"}));
    }

    void putsParticlesBackOnTheFloor() {
        auto floor = std::dynamic_pointer_cast<weft::Collider>(
            registry_.create("{{name}}", weft::ComponentKind::Collider));
        QVERIFY(floor);
        floor->params().set("height", 1.0);
        QCOMPARE(floor->signedDistance(weft::Vec3(0, 3, 0)), weft::Real(2));
        weft::Cloth cloth;
        cloth.addParticle(weft::Vec3(0.5f, 0.8f, 0), 1.0f);
        cloth.addParticle(weft::Vec3(0, 0.5f, 0), 1.0f);
        cloth.addParticle(weft::Vec3(0, 2, 0), 1.0f);
        cloth.pin(cloth.addParticle(weft::Vec3(0, 0, 0), 1.0f));
        cloth.v[0] = weft::Vec3(1, -2, 0);
        cloth.v[1] = weft::Vec3(0, 3, 0);
        cloth.v[2] = weft::Vec3(0, -1, 0);
        weft::StepContext context;
        context.dt = 0.01f;
        floor->resolve(context, cloth);
        QCOMPARE(cloth.x[0], weft::Vec3(0.5f, 1, 0));
        QCOMPARE(cloth.v[0], weft::Vec3(1, 0, 0));
        QCOMPARE(cloth.x[1], weft::Vec3(0, 1, 0));
        QCOMPARE(cloth.v[1], weft::Vec3(0, 3, 0));
        QCOMPARE(cloth.x[2], weft::Vec3(0, 2, 0));
        QCOMPARE(cloth.v[2], weft::Vec3(0, -1, 0));
        QCOMPARE(cloth.x[3], weft::Vec3(0, 0, 0));
    }
};

QTEST_GUILESS_MAIN(Test{{Class}})
#include "test_{{name}}.moc"
)weft";

// ----------------------------------------------------------------------------- constraint

const char* kConstraintHeader =
    R"weft(
#pragma once
// {{name}}: a speed limit. After each substep a particle faster than max_speed is slowed to
// it, keeping its direction.

#include <weft/Constraint.h>

namespace {{name}}_plugin {

class {{Class}} final : public weft::Constraint {
public:
    {{Class}}();

    void project(const weft::StepContext& context, weft::Cloth& cloth) override;

private:
    double maxSpeed_ = 0;
};

}  // namespace {{name}}_plugin
)weft";

const char* kConstraintSource =
    R"weft(
#include "{{Class}}.h"

#include <weft/Cloth.h>

#include <cmath>

namespace {{name}}_plugin {

{{Class}}::{{Class}}() {
    params().real("max_speed", maxSpeed_, 10.0).range(0, 1e6).unit("m/s").group("{{Class}}")
        .help("Largest speed a particle keeps after a substep.");
}

void {{Class}}::project(const weft::StepContext&, weft::Cloth& cloth) {
    const weft::Real limit = static_cast<weft::Real>(maxSpeed_);
    const std::size_t n = cloth.particleCount();
    for (std::size_t p = 0; p < n; ++p) {
        if (cloth.invMass[p] == weft::Real(0)) continue;
        const weft::Real speed = cloth.v[p].norm();
        if (speed > limit) cloth.v[p] *= limit / speed;
    }
}

}  // namespace {{name}}_plugin
)weft";

const char* kConstraintTest =
    R"weft(
// The {{name}} plugin, loaded from its file as weft loads it: with max_speed 1 m/s, a
// particle at (3, 4, 0) m/s (5 m/s) is slowed to (0.6, 0.8, 0); one at 0.5 m/s keeps its
// velocity; a pinned one is not touched; a negative limit is refused.

#include <weft/Cloth.h>
#include <weft/Constraint.h>
#include <weft/Registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QtTest>

class Test{{Class}} : public QObject {
    Q_OBJECT
    weft::Registry registry_;

private slots:
    void initTestCase() {
        const QString file = QDir(QCoreApplication::applicationDirPath()).filePath(PLUGIN_FILE);
        const weft::PluginFileInfo& info = registry_.loadFile(file.toStdString());
        QVERIFY2(info.status == weft::PluginStatus::Loaded, info.message.c_str());
        QCOMPARE(info.types, (std::vector<std::string>{"{{name}}"}));
    }

    void clampsTheSpeed() {
        auto limit = std::dynamic_pointer_cast<weft::Constraint>(
            registry_.create("{{name}}", weft::ComponentKind::Constraint));
        QVERIFY(limit);
        limit->params().set("max_speed", 1.0);
        QVERIFY_THROWS_EXCEPTION(weft::ParameterError, limit->params().set("max_speed", -1.0));
        weft::Cloth cloth;
        cloth.addParticle(weft::Vec3(0, 0, 0), 1.0f);
        cloth.addParticle(weft::Vec3(1, 0, 0), 1.0f);
        cloth.pin(cloth.addParticle(weft::Vec3(2, 0, 0), 1.0f));
        cloth.v[0] = weft::Vec3(3, 4, 0);
        cloth.v[1] = weft::Vec3(0.3f, 0.4f, 0);
        cloth.v[2] = weft::Vec3(3, 4, 0);
        weft::StepContext context;
        context.dt = 0.01f;
        limit->project(context, cloth);
        QVERIFY((cloth.v[0] - weft::Vec3(0.6f, 0.8f, 0)).norm() < 1e-6f);
        QCOMPARE(cloth.v[1], weft::Vec3(0.3f, 0.4f, 0));
        QCOMPARE(cloth.v[2], weft::Vec3(3, 4, 0));
    }
};

QTEST_GUILESS_MAIN(Test{{Class}})
#include "test_{{name}}.moc"
)weft";

struct KindTexts {
    const char* header;
    const char* source;
    const char* test;
    const char* description;
};

KindTexts textsFor(ComponentKind kind) {
    switch (kind) {
    case ComponentKind::Force:
        return {kForceHeader, kForceSource, kForceTest, "The same force on every free particle."};
    case ComponentKind::Integrator:
        return {kIntegratorHeader, kIntegratorSource, kIntegratorTest,
                "Explicit Euler: positions with the old velocities, then velocities."};
    case ComponentKind::Collider:
        return {kColliderHeader, kColliderSource, kColliderTest,
                "A floor at a given height: particles below it are put back on it."};
    case ComponentKind::Constraint:
        return {kConstraintHeader, kConstraintSource, kConstraintTest,
                "A speed limit: faster particles are slowed to max_speed."};
    }
    return {kForceHeader, kForceSource, kForceTest, ""};
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

}  // namespace

std::string className(const std::string& name) {
    std::string result;
    bool upper = true;
    for (char c : name) {
        if (c == '_') {
            upper = true;
            continue;
        }
        result += upper && c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c;
        upper = false;
    }
    return result;
}

std::vector<TemplateFile> pluginTemplate(const std::string& name, ComponentKind kind) {
    const KindTexts texts = textsFor(kind);
    const std::string cls = className(name);
    auto fill = [&](const char* text) {
        // Each text starts on the line after its R"weft( for readability: drop that newline.
        std::string filled = text[0] == '\n' ? text + 1 : text;
        filled = replaceAll(filled, "{{description}}", texts.description);
        filled = replaceAll(filled, "{{name}}", name);
        filled = replaceAll(filled, "{{Class}}", cls);
        return replaceAll(filled, "{{kind}}", componentKindName(kind));
    };
    return {
        {"CMakeLists.txt", fill(kCMakeLists)},
        {cls + ".h", fill(texts.header)},
        {cls + ".cpp", fill(texts.source)},
        {"Plugin.cpp", fill(kPlugin)},
        {"tests/test_" + name + ".cpp", fill(texts.test)},
    };
}

}  // namespace weft::cli
