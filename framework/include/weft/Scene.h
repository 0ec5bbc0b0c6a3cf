#pragma once
// A scene: the cloth's description and the components that act on it, in order, plus the
// timeline of events. What YAML loads and saves, and what a Simulation runs.

#include <weft/ClothSpec.h>
#include <weft/Collider.h>
#include <weft/Component.h>
#include <weft/Constraint.h>
#include <weft/Force.h>
#include <weft/Integrator.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace weft {

// `events: [{at: 2.0, do: pins.release, args: {...}}]`
struct SceneEvent {
    double at = 0;          // simulated seconds
    std::string component;  // component name
    std::string action;
    ActionArgs args;
};

// `tracks: [{param: table.translate, keys: [[0, [0, 0, 0]], [2, [0, 0.5, 0]]]}]`: a real or
// vec3 parameter of a component, keyframed over simulated time. Between two keys the value is
// interpolated linearly; before the first key it is the first key's, after the last the
// last's. The Simulation sets it at the end time of every substep, before the substep runs, so
// that a collider's pose is sampled as finely as the cloth is stepped.
struct SceneTrack {
    struct Key {
        double time = 0;   // s; strictly increasing along the track
        ParamValue value;  // a double or a Vec3d, as the parameter's type
    };
    std::string component;  // component name
    std::string parameter;
    std::vector<Key> keys;

    // The value at `time`; the track must have at least one key.
    ParamValue valueAt(double time) const;
};

// A reason a scene cannot run, with what it concerns, so that a front end can point at it.
struct SceneProblem {
    enum class Kind {
        NoIntegrator,
        DuplicateName,  // two components have one name: `component` is the later of them
        UnknownTarget,  // an event names no component of the scene
        UnknownAction,  // an event names an action its component does not have
        BadTrack,       // a track names no component, no parameter, or one neither real nor vec3
    };
    Kind kind = Kind::NoIntegrator;
    std::string message;
    const Component* component = nullptr;  // the component it concerns, if any
    std::optional<std::size_t> event;      // the event it concerns: an index into events
    std::optional<std::size_t> track;      // the track it concerns: an index into tracks
};

// Where something was written in the scene's file, 1-based.
struct SourceLocation {
    int line = 0;
    int column = 0;
};

class Scene {
public:
    std::string name = "Untitled";
    std::string description;  // one line for a list of scenes (the editor's presets); may be empty
    ClothSpec cloth;
    std::filesystem::path file;  // the YAML it came from; relative paths resolve against it

    std::shared_ptr<Integrator> integrator;
    std::vector<std::shared_ptr<Force>> forces;
    std::vector<std::shared_ptr<Collider>> colliders;
    std::vector<std::shared_ptr<Constraint>> constraints;
    std::vector<SceneEvent> events;
    std::vector<SceneTrack> tracks;

    // Filled by the loader, so that a problem found later (building the cloth, attaching a
    // component) can point at the file: keys "cloth", "cloth.mesh", "cloth.springs", a
    // component's name, and "NAME.PARAM" for each parameter written.
    std::map<std::string, SourceLocation> sourceLocations;

    // The folder that relative paths of this scene resolve against.
    std::filesystem::path baseDirectory() const;

    // Integrator, forces, colliders, constraints, in that order.
    std::vector<Component*> components() const;
    // By name; "integrator" also names the integrator. nullptr when there is none.
    Component* find(const std::string& name) const;

    // Editing the lists (the editor's add, remove and reorder). insert() puts a component
    // into its kind's list at `index` (clamped; -1 = the end) and returns the component it
    // replaced: the old integrator when an integrator is inserted, otherwise null.
    std::shared_ptr<Component> insert(std::shared_ptr<Component> component, int index = -1);
    // Takes a component out of its list; returns its former index, or -1 if absent.
    int remove(const Component& component);
    // Position within its kind's list (0 for the integrator), or -1 if absent.
    int indexOf(const Component& component) const;
    // The shared pointer that holds a component of this scene, or null.
    std::shared_ptr<Component> share(const Component& component) const;

    // `--set NAME.PARAM=VALUE`: parses and sets; throws ParameterError naming what is wrong.
    // `NAME.enabled=false` switches a component off.
    void setFromAssignment(const std::string& assignment);

    // Whether a track animates NAME.PARAM (the editor shows such a parameter as animated).
    bool isTracked(const std::string& component, const std::string& parameter) const;
    // Sets every track's parameter to its value at `time`. A track that names no parameter
    // (a problem of its own) is passed over.
    void applyTracks(double time);

    // Problems that keep the scene from running: no integrator, duplicate component names,
    // events naming unknown components or actions, tracks naming unknown parameters, in that
    // order. Empty when the scene is
    // sound.
    std::vector<SceneProblem> problems() const;
};

}  // namespace weft
