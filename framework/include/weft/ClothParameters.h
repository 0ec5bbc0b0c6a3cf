#pragma once
// The cloth's description (ClothSpec) through the same reflection as a component's
// parameters: a ParamSpec per field, read and written by name. The editor's cloth panel is
// built from these specs with the component panels' editors, and `--set cloth.FIELD=VALUE`
// on the command line sets the same fields with the same value grammar and checks.
//
// Names follow the scene file's keys: `source` (grid or mesh), `grid.rows`, `grid.cols`,
// `grid.width`, `grid.height`, `grid.origin`, `grid.plane`, `mesh`, `mass_mode`, `mass`,
// `structural.enabled`, `structural.stiffness`, `structural.damping` (and the same for
// `shear` and `bend`), `texture`.

#include <weft/ClothSpec.h>
#include <weft/Parameter.h>

#include <string>
#include <vector>

namespace weft {

// The name under which messages, `--set` and the editor speak of the cloth's fields.
inline constexpr const char* kClothName = "cloth";

// Every field, in the order a panel shows them; the spec's group is the panel section.
const std::vector<ParamSpec>& clothFieldSpecs();
// nullptr for an unknown name.
const ParamSpec* findClothField(const std::string& name);

// The field's value in `cloth`. Throws ParameterError for an unknown name.
ParamValue clothFieldValue(const ClothSpec& cloth, const std::string& name);
// Checks the value as the scene loader does (type, range, a size > 0, a grid of at least
// 2 × 2) and writes it; throws ParameterError("cloth", name, ...) and leaves `cloth` as it was
// when the value is refused. Switching `source` to grid gives a default grid where there was
// none, to mesh keeps the path (empty until one is set). Setting `mass` with `mass_mode`
// per_vertex gives every vertex that mass (a list of masses becomes one value).
void setClothField(ClothSpec& cloth, const std::string& name, const ParamValue& value);
// The command line's text form: parsed by the value grammar of `--set`, then set.
void setClothFieldFromString(ClothSpec& cloth, const std::string& name, const std::string& text);

}  // namespace weft
