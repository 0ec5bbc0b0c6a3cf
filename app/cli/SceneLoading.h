#pragma once
// Loading a scene for `run` and `validate`: parse, apply --set, build the cloth and attach
// the components, printing every problem as file:line:column: message on stderr.

#include <weft/Registry.h>
#include <weft/Scene.h>
#include <weft/Simulation.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace weft::cli {

struct LoadedScene {
    Scene scene;
    std::unique_ptr<Simulation> simulation;  // refers to scene: LoadedScene never moves
};

// nullptr when the scene is bad input (the messages are printed already, on `messages`:
// stderr, or what a sweep's run keeps for its manifest).
std::unique_ptr<LoadedScene> loadRunnableScene(const std::string& file, const Registry& registry,
                                               const std::vector<std::string>& assignments,
                                               std::ostream& messages = std::cerr);

}  // namespace weft::cli
