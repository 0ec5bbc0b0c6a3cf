#pragma once
// Components that fail on purpose, for the bad-input and non-finite guard tests: what a
// plugin with a bug does to a running scene. Each fails at one chosen step, so that a test
// knows exactly which step and particle the message must name.
#include <weft/Cloth.h>
#include <weft/Force.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace fake {

// At step `at_step` (0 is the first), sets the x component of the force on particle
// `particle` to NaN, as a division by zero in a force would; every other step adds nothing.
class NanForce : public weft::Force {
public:
    NanForce() {
        params().integer("at_step", atStep_, 0).min(0).help("Step at which the NaN appears.");
        params().integer("particle", particle_, 0).min(0).help("Particle that gets it.");
    }
    void addForces(const weft::StepContext& context, weft::Cloth& cloth) override {
        if (context.step != atStep_ || std::size_t(particle_) >= cloth.particleCount()) return;
        cloth.force[std::size_t(particle_)].x() = std::numeric_limits<weft::Real>::quiet_NaN();
    }

private:
    int atStep_ = 0;
    int particle_ = 0;
};

// Throws std::runtime_error("the fake widget jammed") from addForces at step `at_step`.
class ThrowingForce : public weft::Force {
public:
    ThrowingForce() {
        params().integer("at_step", atStep_, 0).min(0).help("Step at which it throws.");
    }
    void addForces(const weft::StepContext& context, weft::Cloth&) override {
        if (context.step == atStep_) throw std::runtime_error("the fake widget jammed");
    }

private:
    int atStep_ = 0;
};

// Ends the process with abort() from addForces at step `at_step`: a plugin that crashes, which
// no exception handler can catch (the sweep test: a crashed run is recorded as failed).
class CrashingForce : public weft::Force {
public:
    CrashingForce() {
        params().integer("at_step", atStep_, 0).min(0).help("Step at which it crashes.");
    }
    void addForces(const weft::StepContext& context, weft::Cloth&) override {
        if (context.step == atStep_) std::abort();
    }

private:
    int atStep_ = 0;
};

// Its constructor throws std::runtime_error("no licence for this force").
class ThrowingConstructorForce : public weft::Force {
public:
    ThrowingConstructorForce() { throw std::runtime_error("no licence for this force"); }
    void addForces(const weft::StepContext&, weft::Cloth&) override {}
};

}  // namespace fake
