#include "FailingComponents.h"

#include <weft/PluginApi.h>

static void registerFailing(weft::ComponentRegistrar& registrar) {
    registrar.add<fake::NanForce>("fake_nan_force",
                                  "Writes NaN into one particle's force at one step.");
    registrar.add<fake::ThrowingForce>("fake_throwing_force", "Throws from addForces at one step.");
    registrar.add<fake::CrashingForce>("fake_crashing_force", "Aborts the process at one step.");
    // add<T>() makes a T to read its kind, which this one cannot survive: described by hand.
    weft::ComponentInfo info;
    info.type = "fake_throwing_constructor";
    info.kind = weft::ComponentKind::Force;
    info.description = "Throws from its constructor.";
    info.create = [] {
        return std::unique_ptr<weft::Component>(new fake::ThrowingConstructorForce());
    };
    registrar.add(std::move(info));
}

WEFT_PLUGIN("fake_failing", "1.0.0", "Components that fail while a scene loads or runs",
            registerFailing)
