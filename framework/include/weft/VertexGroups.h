#pragma once
// Named sets of a cloth's vertices, as a mesh file gives them (an OBJ's `g` groups and `o`
// objects, a glTF's nodes below its top one), and the lookups by which a scene names
// vertices without their indices: `pins: {group: waist}`, `{color: [1, 0, 0]}`.

#include <weft/Types.h>

#include <string>
#include <vector>

namespace weft {

struct Cloth;

struct VertexGroup {
    std::string name;
    std::vector<Index> vertices;  // ascending, each once
};

// The group of that name, or nullptr.
const VertexGroup* findGroup(const Cloth& cloth, const std::string& name);
// "waist, hem, sleeve_l" (or "none" for a cloth without groups), for messages and panels.
std::string groupNames(const Cloth& cloth);

// The vertices whose colour is within `tolerance` of `color` in each channel (ascending).
// A file's 8-bit colour c arrives as c / 255, so the default is half a step of 8 bits.
constexpr double kColorTolerance = 0.5 / 255.0;
std::vector<Index> verticesOfColor(const Cloth& cloth, const Vec3d& color,
                                   double tolerance = kColorTolerance);

}  // namespace weft
