#pragma once
// An OBJ file's `v` and `vt` lines as the tests read them, with the standard library alone:
// the independent truth that a loaded cloth and an exported cache are compared with.

#include <weft/Types.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace weft::test {

struct ObjLines {
    std::vector<Vec3> v;   // positions, in file order
    std::vector<Vec2> vt;  // texture coordinates, in file order
};

inline ObjLines readObjLines(const std::string& file) {
    std::ifstream in(file);
    ObjLines lines;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string keyword;
        float a, b, c;
        if (!(words >> keyword)) continue;
        if (keyword == "v" && words >> a >> b >> c) lines.v.emplace_back(a, b, c);
        if (keyword == "vt" && words >> a >> b) lines.vt.emplace_back(a, b);
    }
    return lines;
}

}  // namespace weft::test
