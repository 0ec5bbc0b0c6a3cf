#pragma once
// Figures measured on a cloth: what `weft run` prints and `--stats` writes.

#include <weft/Cloth.h>

#include <cstddef>

namespace weft {

struct ClothStats {
    double kineticEnergy = 0;     // J, free particles
    double maxStrain = 0;         // max |l - L0| / L0 over structural springs
    double meanAbsStrain = 0;     // mean |l - L0| / L0 over structural springs
    std::size_t tornSprings = 0;  // removed since the cloth was built
    double lowestY = 0;           // minimum particle height, m
};

ClothStats measure(const Cloth& cloth);

// True when every position and velocity is finite; otherwise `where` gets the first
// offending particle and quantity ("position of particle 12 = (nan, 0, 0)").
bool isFinite(const Cloth& cloth, std::string* where = nullptr);
// The same test for particles [begin, end) only, without the description: for a check split
// between threads.
bool isFiniteRange(const Cloth& cloth, std::size_t begin, std::size_t end);

}  // namespace weft
