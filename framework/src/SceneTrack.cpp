// Tracks: keyframed parameters (Scene.h).

#include <weft/Scene.h>

#include <algorithm>

namespace weft {

namespace {

ParamValue blend(const ParamValue& a, const ParamValue& b, double s) {
    if (const auto* x = std::get_if<double>(&a)) return *x + s * (std::get<double>(b) - *x);
    const Vec3d& p = std::get<Vec3d>(a);
    return Vec3d(p + s * (std::get<Vec3d>(b) - p));
}

}  // namespace

ParamValue SceneTrack::valueAt(double time) const {
    if (time <= keys.front().time) return keys.front().value;
    if (time >= keys.back().time) return keys.back().value;
    const auto next = std::upper_bound(keys.begin(), keys.end(), time,
                                       [](double t, const Key& key) { return t < key.time; });
    const Key& before = *(next - 1);
    return blend(before.value, next->value, (time - before.time) / (next->time - before.time));
}

bool Scene::isTracked(const std::string& component, const std::string& parameter) const {
    return std::any_of(tracks.begin(), tracks.end(), [&](const SceneTrack& track) {
        return track.component == component && track.parameter == parameter;
    });
}

void Scene::applyTracks(double time) {
    for (const SceneTrack& track : tracks) {
        if (track.keys.empty()) continue;
        Component* target = find(track.component);
        if (!target || !target->params().contains(track.parameter)) continue;
        target->params().set(track.parameter, track.valueAt(time));
    }
}

}  // namespace weft
