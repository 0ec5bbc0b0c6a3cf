// One plugin in successive builds, for the live reload tests: compiled once per version
// with FAKE_VERSION = 1, 2 or 3.
//
//   version 1: fake_reloadable_force pushes every particle along +y with `gain` newtons;
//              its parameters are gain, legacy_scale and label (a string); it also provides
//              fake_reloadable_marker, a constraint that does nothing.
//   every version: fake_reloadable_holder, a constraint that pins `vertex` when attached
//              (as the pins constraint does) and frees it with its `release` action.
//   version 2: the force is gain * boost newtons, boost being a new parameter whose default
//              2 doubles the push; gain allows at most 50 N instead of 100, legacy_scale
//              is gone, label is now an int, and fake_reloadable_marker is gone.
//   version 3: version 2, plus a type that fake_good provides already (fake_force).

#include "FakeComponents.h"

#include <weft/Constraint.h>
#include <weft/PluginApi.h>

#ifndef FAKE_VERSION
#error "build fake_reloadable.cpp with FAKE_VERSION defined"
#endif

#define FAKE_STRING(x) #x
#define FAKE_VERSION_TEXT(x) FAKE_STRING(x) ".0.0"

namespace fake {

class ReloadableForce : public weft::Force {
public:
    ReloadableForce() {
        params()
            .real("gain", gain_, 1.0)
            .range(0.0, FAKE_VERSION == 1 ? 100.0 : 50.0)
            .unit("N")
            .help("Push along +y.");
#if FAKE_VERSION == 1
        params().real("legacy_scale", legacyScale_, 1.0).help("Only in the first build.");
        params().string("label", label_, "first").help("A string in the first build.");
#else
        params().real("boost", boost_, 2.0).range(0.0, 10.0).help("Multiplies the push.");
        params().integer("label", label_, 7).help("An int from the second build on.");
#endif
    }
    void addForces(const weft::StepContext&, weft::Cloth& cloth) override {
        const weft::Vec3 push(0, weft::Real(gain_ * boost_), 0);
        for (auto& f : cloth.force) f += push;
    }

private:
    double gain_ = 0;
    double boost_ = 1.0;
#if FAKE_VERSION == 1
    double legacyScale_ = 0;
    std::string label_;
#else
    int label_ = 0;
#endif
};

class Marker : public weft::Constraint {};

class Holder : public weft::Constraint {
public:
    Holder() {
        params().integer("vertex", vertex_, 0).min(0);
        addAction({"release",
                   "Frees the particle.",
                   {},
                   [this](weft::ActionContext& context, const weft::ActionArgs&) {
                       context.cloth.unpin(vertex_);
                   }});
    }
    void attach(weft::Cloth& cloth) override {
        if (static_cast<std::size_t>(vertex_) >= cloth.particleCount())
            throw weft::ParameterError(name() + ".vertex: no vertex " + std::to_string(vertex_));
        cloth.pin(vertex_);
    }

private:
    int vertex_ = 0;
};

}  // namespace fake

static void registerReloadable(weft::ComponentRegistrar& registrar) {
    registrar.add<fake::ReloadableForce>("fake_reloadable_force",
                                         "Pushes every particle along +y.");
    registrar.add<fake::Holder>("fake_reloadable_holder", "Pins one particle until released.");
#if FAKE_VERSION == 1
    registrar.add<fake::Marker>("fake_reloadable_marker", "Does nothing; only in the first build.");
#endif
#if FAKE_VERSION == 3
    registrar.add<fake::ConstantForce>("fake_force", "A clash with fake_good.");
#endif
}

WEFT_PLUGIN("fake_reloadable", FAKE_VERSION_TEXT(FAKE_VERSION), "One plugin in several builds",
            registerReloadable)
