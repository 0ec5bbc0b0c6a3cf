#include <weft/Cloth.h>
#include <weft/VertexGroups.h>

#include <cmath>

namespace weft {

const VertexGroup* findGroup(const Cloth& cloth, const std::string& name) {
    for (const VertexGroup& group : cloth.groups)
        if (group.name == name) return &group;
    return nullptr;
}

std::string groupNames(const Cloth& cloth) {
    if (cloth.groups.empty()) return "none";
    std::string names;
    for (const VertexGroup& group : cloth.groups) names += (names.empty() ? "" : ", ") + group.name;
    return names;
}

std::vector<Index> verticesOfColor(const Cloth& cloth, const Vec3d& color, double tolerance) {
    std::vector<Index> found;
    for (std::size_t p = 0; p < cloth.color.size(); ++p)
        if ((cloth.color[p].cast<double>() - color).cwiseAbs().maxCoeff() <= tolerance)
            found.push_back(Index(p));
    return found;
}

}  // namespace weft
