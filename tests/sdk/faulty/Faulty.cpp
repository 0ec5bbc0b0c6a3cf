// Two forces with a bug each: what weft must report naming the plugin and the component.

#include <weft/Cloth.h>
#include <weft/Force.h>
#include <weft/PluginApi.h>

#include <stdexcept>

namespace {

// Its constructor throws, as one that reads a missing file would.
class ThrowsWhenCreated final : public weft::Force {
public:
    ThrowsWhenCreated() { throw std::runtime_error("the calibration table is missing"); }
    void addForces(const weft::StepContext&, weft::Cloth&) override {}
};

// Throws from addForces at step `at_step` (0 is the first).
class ThrowsInStep final : public weft::Force {
public:
    ThrowsInStep() {
        params().integer("at_step", atStep_, 3).min(0).help("Step at which it throws.");
    }
    void addForces(const weft::StepContext& context, weft::Cloth&) override {
        if (context.step == atStep_) throw std::runtime_error("the gust table ran out");
    }

private:
    int atStep_ = 3;
};

void registerComponents(weft::ComponentRegistrar& registrar) {
    registrar.add<ThrowsInStep>("faulty_step", "Throws from addForces at one step.");
    // add<T>() makes a T to read its kind, which this one does not survive: described by hand.
    weft::ComponentInfo info;
    info.type = "faulty_constructor";
    info.kind = weft::ComponentKind::Force;
    info.description = "Throws from its constructor.";
    info.create = [] { return std::unique_ptr<weft::Component>(new ThrowsWhenCreated()); };
    registrar.add(std::move(info));
}

}  // namespace

WEFT_PLUGIN("faulty", "1.0.0", "Forces that fail while a scene loads or runs", registerComponents)
