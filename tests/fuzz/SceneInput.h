#pragma once
// The scene fuzzer's code path, shared with the regression test that replays its findings:
// bytes parsed as a scene file (SceneIO parse and validation), the scene saved and parsed
// again (the writer's round trip), then, within a budget, the cloth built, the components
// attached and two steps run.

#include <weft/Registry.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace weft::fuzz {

enum class InputOutcome {
    Refused,  // a documented error (SceneError, BuildError, ParameterError, SimulationError)
    Loaded,   // parsed, built and stepped (or parsed and built when stepping is over budget)
    Skipped   // parsed, but building is over budget or names a mesh outside the data folder
};

const char* inputOutcomeName(InputOutcome outcome);

struct InputResult {
    InputOutcome outcome = InputOutcome::Refused;
    std::string message;  // the refusal's text, or why it was skipped
};

// The fuzz budget: a grid larger than this is not built (an input a few bytes long may ask
// for billions of particles; refusing them is the loader's job, see docs/reliability.md).
inline constexpr long kMaxBuiltParticles = 1 << 16;
// Steps run only when particles and springs times substeps times solver iterations is
// below this (the default scene, 1024 particles and 5826 springs at 10 substeps, is 68500),
// so that one input takes milliseconds under the sanitizers, not seconds.
inline constexpr double kMaxStepWork = 3e5;
// What a collider of the cloth against itself (one without a surface of its own, such as
// self_collision) multiplies that work by (SceneInput.cpp says why).
inline constexpr double kSelfCollisionWork = 16;

// The scene is named dataDirectory/fuzz_input.yaml, so that relative mesh paths resolve in
// the test data folder; a mesh outside that folder is never read. Throws FuzzFinding.
InputResult runSceneInput(std::string_view bytes, const Registry& registry,
                          const std::filesystem::path& dataDirectory);

}  // namespace weft::fuzz
