// The `tracks:` section: {param: COMPONENT.PARAM, keys: [[SECONDS, VALUE], ...]}, times
// strictly increasing, each value checked against the parameter's spec.

#include "SceneTracks.h"

#include <string>

namespace weft::detail {

namespace {

const std::vector<std::string> kTrackKeys = {"param", "keys"};
const char* const kTrackForm = "{param: COMPONENT.PARAM, keys: [[SECONDS, VALUE], ...]}";

// The spec of the parameter a track names, when the component and the parameter exist and
// the parameter can be keyframed.
const ParamSpec* keyframedSpec(const Scene& scene, const SceneTrack& track) {
    const Component* target = scene.find(track.component);
    const Parameter* parameter = target ? target->params().find(track.parameter) : nullptr;
    if (!parameter) return nullptr;
    const ParamType type = parameter->spec.type;
    return type == ParamType::Real || type == ParamType::Vec3 ? &parameter->spec : nullptr;
}

bool readTarget(SceneReader& reader, const Field& f, const std::string& what, SceneTrack& track) {
    const auto target = reader.text(f, what + ".param");
    if (!target) return false;
    const auto parts = splitComponentDot(*target);
    if (!parts) {
        reader.error(f.where(),
                     what + ".param: expected COMPONENT.PARAM (like table.translate), got " +
                         describe(f.value));
        return false;
    }
    track.component = parts->first;
    track.parameter = parts->second;
    return true;
}

bool readKeys(SceneReader& reader, const Field& f, const std::string& what, const ParamSpec* spec,
              SceneTrack& track) {
    if (!f.value.IsSequence() || f.value.size() == 0) {
        reader.error(f.where(), what + ".keys: expected a list of [SECONDS, VALUE] pairs, got " +
                                    describe(f.value));
        return false;
    }
    bool ok = true;
    for (std::size_t k = 0; k < f.value.size(); ++k) {
        const YAML::Node item = f.value[k];
        const std::string key = what + ".keys[" + std::to_string(k) + "]";
        if (!item.IsSequence() || item.size() != 2) {
            reader.error(whereOf(item), key + ": expected [SECONDS, VALUE], got " + describe(item));
            ok = false;
            continue;
        }
        const Field time{key, item, item[0]};
        const auto seconds = reader.nonNegative(time, key + " (its time)");
        if (!seconds) {
            ok = false;
            continue;
        }
        if (!track.keys.empty() && !(*seconds > track.keys.back().time)) {
            reader.error(time.where(), key + ": the time " + describe(item[0]) +
                                           " s does not come after the key before it; a track's "
                                           "times must be strictly increasing");
            ok = false;
            continue;
        }
        SceneTrack::Key parsed{*seconds, 0.0};
        // Without the parameter there is nothing to check the value against; that problem
        // is reported on its own.
        if (spec) {
            const Field value{key, item, item[1]};
            const auto read = reader.paramValue(*spec, value, track.component);
            if (!read) {
                ok = false;
                continue;
            }
            try {
                parsed.value = checkValue(*spec, *read, track.component);
            } catch (const ParameterError& e) {
                reader.error(value.where(), key + ": " + e.what());
                ok = false;
                continue;
            }
        }
        track.keys.push_back(std::move(parsed));
    }
    return ok;
}

}  // namespace

void readTracks(SceneReader& reader, const Field& f, Scene& scene, std::vector<Where>& places) {
    if (f.value.IsNull()) return;
    if (!f.value.IsSequence()) {
        reader.error(f.where(), std::string("tracks: expected a list of ") + kTrackForm + ", got " +
                                    describe(f.value));
        return;
    }
    for (std::size_t t = 0; t < f.value.size(); ++t) {
        const YAML::Node item = f.value[t];
        const std::string what = "tracks[" + std::to_string(t) + "]";
        const auto fields = reader.readMap(item, whereOf(item), what);
        if (!fields) continue;
        reader.checkKeys(*fields, kTrackKeys, what);
        SceneTrack track;
        const Field* param = fields->find("param");
        const Field* keys = fields->find("keys");
        if (!param) reader.error(whereOf(item), what + " has no `param` (COMPONENT.PARAM)");
        if (!keys) reader.error(whereOf(item), what + " has no `keys` ([[SECONDS, VALUE], ...])");
        if (!param || !keys || !readTarget(reader, *param, what, track)) continue;
        if (!readKeys(reader, *keys, what, keyframedSpec(scene, track), track)) continue;
        scene.tracks.push_back(std::move(track));
        places.push_back(param->where());
    }
}

}  // namespace weft::detail
