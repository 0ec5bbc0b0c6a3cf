#include "SceneInput.h"

#include "ClothInvariants.h"
#include "DataFolder.h"
#include "FuzzFinding.h"

#include <weft/ClothBuilder.h>
#include <weft/Roles.h>
#include <weft/SceneIO.h>
#include <weft/Simulation.h>
#include <weft/SurfaceCollider.h>

#include <algorithm>

namespace weft::fuzz {

const char* inputOutcomeName(InputOutcome outcome) {
    switch (outcome) {
    case InputOutcome::Refused: return "refused";
    case InputOutcome::Loaded: return "loaded";
    case InputOutcome::Skipped: return "skipped";
    }
    return "?";
}

namespace {

// The file may be named in the scene as any path; only files inside the data folder are
// read.
bool meshInside(const Scene& scene, const std::filesystem::path& dataDirectory) {
    return isInsideFolder(scene.cloth.mesh, scene.baseDirectory(), dataDirectory);
}

// Solver iterations multiply the cost of a step: `iterations` (xpbd, stretch_limit) and
// `max_iterations` (implicit_euler) of every component. Self-collision's pair tests in a
// tangled cloth (one that starts through a collider, say: the first steps push it out) cost
// a hundred passes over the springs; counted as kSelfCollisionWork, the largest cloth it
// steps is about 300 particles at 10 substeps, a few seconds in that state under the
// sanitizers.
double stepWork(const Scene& scene, const Cloth& cloth) {
    double work = double(cloth.particleCount() + cloth.springs.size());
    if (scene.integrator) work *= double(std::max(1, scene.integrator->substeps()));
    for (const Component* c : scene.components()) {
        for (const char* name : {"iterations", "max_iterations"})
            if (const Parameter* p = c->params().find(name); p && p->spec.type == ParamType::Int)
                work *= double(std::max<std::int64_t>(1, c->params().getInt(name)));
        // A collider with no solid of its own tests the cloth against itself.
        if (c->kind() == ComponentKind::Collider && !roleOf<SurfaceCollider>(*c))
            work *= kSelfCollisionWork;
    }
    return work;
}

// Everything that loads must save to text that loads again and saves the same.
void checkRoundTrip(const Scene& scene, const Registry& registry) {
    const std::string saved = sceneToYaml(scene);
    Scene again;
    try {
        again = parseScene(saved, scene.file.string(), registry);
    } catch (const SceneError& e) {
        throw FuzzFinding("the saved scene does not load again:\n" + std::string(e.what()) +
                          "\n--- saved text ---\n" + saved);
    }
    const std::string resaved = sceneToYaml(again);
    if (resaved != saved)
        throw FuzzFinding("saving the reloaded scene gives other text:\n--- first ---\n" + saved +
                          "\n--- second ---\n" + resaved);
}

}  // namespace

InputResult runSceneInput(std::string_view bytes, const Registry& registry,
                          const std::filesystem::path& dataDirectory) {
    const std::string file = (dataDirectory / "fuzz_input.yaml").string();
    Scene scene;
    try {
        scene = parseScene(std::string(bytes), file, registry);
    } catch (const SceneError& e) {
        if (e.diagnostics().empty()) throw FuzzFinding("a SceneError without a diagnostic");
        return {InputOutcome::Refused, e.what()};
    } catch (const FuzzFinding&) {
        throw;
    } catch (const std::exception& e) {
        throwUndocumented("parseScene", e);
    }
    checkRoundTrip(scene, registry);

    if (scene.cloth.grid) {
        const long particles = long(scene.cloth.grid->rows) * long(scene.cloth.grid->cols);
        if (particles > kMaxBuiltParticles)
            return {InputOutcome::Skipped, std::to_string(particles) + " particles"};
    } else if (!meshInside(scene, dataDirectory)) {
        return {InputOutcome::Skipped, "mesh outside the data folder: " + scene.cloth.mesh};
    }

    try {
        Simulation simulation(scene);
        if (std::string problem = clothInvariantProblem(simulation.cloth()); !problem.empty())
            throw FuzzFinding("the built cloth is unsound: " + problem);
        if (stepWork(scene, simulation.cloth()) > kMaxStepWork) return {InputOutcome::Loaded, {}};
        simulation.step();
        simulation.step();
        simulation.reset();  // attaches every component to the cloth again
    } catch (const BuildError& e) {
        return {InputOutcome::Refused, e.what()};
    } catch (const ParameterError& e) {
        return {InputOutcome::Refused, e.what()};
    } catch (const SimulationError& e) {
        return {InputOutcome::Refused, e.what()};
    } catch (const FuzzFinding&) {
        throw;
    } catch (const std::exception& e) {
        throwUndocumented("building or stepping the scene", e);
    }
    return {InputOutcome::Loaded, {}};
}

}  // namespace weft::fuzz
