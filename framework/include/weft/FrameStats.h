#pragma once
// The figures of a simulation at one moment, as `weft run --stats` writes them and the
// editor plots them: one function measures both, so that the same scene gives the same
// numbers in either.

#include <weft/Simulation.h>

#include <cstdint>
#include <string>

namespace weft {

struct FrameStats {
    std::int64_t step = 0;
    double time = 0;              // simulated seconds
    double kineticEnergy = 0;     // J, free particles (measure())
    double potentialEnergy = 0;   // J, the enabled forces that have one (potentialEnergy())
    double maxStrain = 0;         // max |l - L0| / L0 over structural springs
    double meanAbsStrain = 0;     // mean of the same
    std::size_t tornSprings = 0;  // removed since the cloth was built
    double lowestY = 0;           // minimum particle height, m

    double totalEnergy() const { return kineticEnergy + potentialEnergy; }
};

// The potential energy of every enabled conservative force of the scene, J.
double potentialEnergy(const Simulation& simulation);

// The simulation's figures now.
FrameStats measureFrame(const Simulation& simulation);

// The CSV of `weft run --stats`: its header line (without the line end) and one row for a
// frame of that number, each value with 9 significant digits.
std::string statsCsvHeader();
std::string statsCsvRow(int frame, const FrameStats& stats);

}  // namespace weft
