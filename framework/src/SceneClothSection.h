#pragma once
// The `cloth:` section of a scene file.

#include "SceneReader.h"

#include <weft/ClothSpec.h>

#include <map>
#include <string>

namespace weft::detail {

// Reads `f` (the `cloth:` field) into `cloth`, reporting every problem to `reader`. `places`
// gets where the cloth and each of its parts were written: "cloth", "cloth.grid", ...
void readCloth(SceneReader& reader, const Field& f, ClothSpec& cloth,
               std::map<std::string, Where>& places);

}  // namespace weft::detail
