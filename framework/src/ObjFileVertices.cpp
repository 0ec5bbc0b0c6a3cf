#include "ObjFileVertices.h"

#include <assimp/fast_atof.h>

#include <fstream>
#include <string>

namespace weft {

namespace {

// What assimp's number parser throws at a word that is not a number (its own exception type
// is not exported by the library).
struct NotANumber {
    template <class... Parts>
    explicit NotANumber(Parts&&...) {}
};

}  // namespace

std::vector<Vec3> objFileVertices(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::vector<Vec3> vertices;
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t at = line.find_first_not_of(" \t");
        if (at == std::string::npos || line.size() < at + 2 || line[at] != 'v' ||
            (line[at + 1] != ' ' && line[at + 1] != '\t'))
            continue;
        // Up to seven numbers: x y z, x y z w (homogeneous, divided as assimp does) or
        // x y z r g b (a colour).
        ai_real value[7] = {};
        int count = 0;
        const char* c = line.c_str() + at + 2;
        try {
            while (count < 7) {
                while (*c == ' ' || *c == '\t') ++c;
                if (*c == '\0' || *c == '\r' || *c == '#') break;
                c = Assimp::fast_atoreal_move<ai_real, NotANumber>(c, value[count]);
                ++count;
                while (*c != '\0' && *c != ' ' && *c != '\t') ++c;
            }
        } catch (const NotANumber&) {
            // Not a number assimp reads: its own reading of the file fails or differs, and
            // the positions then do not match (the loader falls back to assimp's order).
        }
        Vec3 p = Vec3(Real(value[0]), Real(value[1]), Real(value[2]));
        if (count == 4 && value[3] != 0) p /= Real(value[3]);
        vertices.push_back(p);
    }
    return vertices;
}

}  // namespace weft
