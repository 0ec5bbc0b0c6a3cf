#pragma once
// Weft's own STL reader (binary and ASCII), used by the mesh loader instead of assimp's.
// Assimp's ASCII STL importer keeps the mesh and the node it had begun when it gives up on a
// file (2.5 KB lost for each bad file: a gigabyte over the fuzzer's million runs), and STL is
// small enough to read exactly.
//
// A file is binary when its length is 84 + 50 × N bytes, N being the facet count in bytes 80
// to 83 (little-endian), as assimp decides: some binary files begin with `solid` too. Any
// other file must be ASCII:
//
//     solid NAME
//       facet normal NX NY NZ
//         outer loop
//           vertex X Y Z      (three times)
//         endloop
//       endfacet              (any number of facets)
//     endsolid NAME
//
// with keywords in any case, several solids one after the other, and nothing but spaces
// after the last. The normals are read (three numbers each) and not used: the cloth takes
// its normals from its triangles. Every corner must be finite. A binary file's attribute
// bytes (a colour in some writers' files, in no standard way) are skipped.

#include <weft/Types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace weft {

struct StlMesh {
    // Three corners per facet, facet after facet in file order, as assimp numbered them.
    std::vector<Vec3> corners;
    // The ASCII solids' names (the first word after `solid`, empty when there is none), and
    // the solid of each facet; a binary file has one solid with no name.
    std::vector<std::string> solids;
    std::vector<std::uint32_t> solidOfFacet;
};

// True when the file is to be read as STL: the extension .stl (any case).
bool looksLikeStl(const std::filesystem::path& file);

// Throws BuildError ("cloth.mesh") naming the file, the place (the line for ASCII, the facet
// and its byte for binary) and what was expected there.
StlMesh readStl(const std::filesystem::path& file);

}  // namespace weft
