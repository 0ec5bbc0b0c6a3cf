#include <weft/AnimationRecording.h>
#include <weft/Drawable.h>
#include <weft/Roles.h>

#include <set>

namespace weft {

std::vector<ColliderSurface> colliderSurfaces(const Simulation& simulation) {
    std::vector<ColliderSurface> surfaces;
    std::set<std::string> taken;
    for (const auto& collider : simulation.scene().colliders) {
        if (!collider || !collider->enabled()) continue;
        const Drawable* drawable = roleOf<Drawable>(static_cast<const Component&>(*collider));
        if (!drawable) continue;
        std::string name = collider->name();
        for (int k = 2; !taken.insert(name).second; ++k)
            name = collider->name() + "_" + std::to_string(k);
        surfaces.push_back({name, drawable->renderMesh()});
    }
    return surfaces;
}

std::filesystem::path sceneTexture(const Scene& scene) {
    if (scene.cloth.texture.empty()) return {};
    const std::filesystem::path texture(scene.cloth.texture);
    return texture.is_absolute() ? texture : scene.baseDirectory() / texture;
}

bool recordAnimation(Simulation& simulation, AnimationWriter* writer, const RecordingPlan& plan,
                     const RecordingCallbacks& callbacks) {
    int frame = 0;
    const auto emit = [&] {
        if (writer)
            writer->addFrame(simulation.cloth(), plan.withColliders
                                                     ? colliderSurfaces(simulation)
                                                     : std::vector<ColliderSurface>{});
        if (callbacks.frame) callbacks.frame(frame);
        ++frame;
    };
    const long long every = plan.every < 1 ? 1 : plan.every;
    emit();
    for (long long s = 1; s <= plan.steps; ++s) {
        simulation.step();
        if (s % every == 0) emit();
        if (callbacks.progress && !callbacks.progress(s)) return false;
    }
    if (writer) writer->finish();
    return true;
}

bool writeSnapshots(Simulation& simulation,
                    const std::vector<std::shared_ptr<const SimulationSnapshot>>& frames,
                    AnimationWriter& writer, long long every, bool withColliders,
                    const std::function<bool(long long done)>& progress) {
    if (every < 1) every = 1;
    for (std::size_t f = 0; f < frames.size(); f += std::size_t(every)) {
        if (!frames[f]) continue;
        simulation.restore(*frames[f]);
        writer.addFrame(simulation.cloth(), withColliders ? colliderSurfaces(simulation)
                                                          : std::vector<ColliderSurface>{});
        if (progress && !progress((long long)f + 1)) return false;
    }
    writer.finish();
    return true;
}

}  // namespace weft
