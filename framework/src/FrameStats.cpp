#include <weft/FrameStats.h>
#include <weft/Stats.h>

#include <cstdio>

namespace weft {

double potentialEnergy(const Simulation& simulation) {
    double energy = 0;
    for (const auto& force : simulation.scene().forces)
        if (force->enabled())
            if (const auto e = force->potentialEnergy(simulation.cloth())) energy += *e;
    return energy;
}

FrameStats measureFrame(const Simulation& simulation) {
    const ClothStats cloth = measure(simulation.cloth());
    FrameStats stats;
    stats.step = simulation.steps();
    stats.time = simulation.time();
    stats.kineticEnergy = cloth.kineticEnergy;
    stats.potentialEnergy = potentialEnergy(simulation);
    stats.maxStrain = cloth.maxStrain;
    stats.meanAbsStrain = cloth.meanAbsStrain;
    stats.tornSprings = cloth.tornSprings;
    stats.lowestY = cloth.lowestY;
    return stats;
}

std::string statsCsvHeader() {
    return "frame,step,time,kinetic_energy,potential_energy,max_strain,mean_abs_strain,"
           "torn_springs,lowest_y";
}

std::string statsCsvRow(int frame, const FrameStats& s) {
    char row[320];
    std::snprintf(row, sizeof row, "%d,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%.9g", frame,
                  static_cast<long long>(s.step), s.time, s.kineticEnergy, s.potentialEnergy,
                  s.maxStrain, s.meanAbsStrain, s.tornSprings, s.lowestY);
    return row;
}

}  // namespace weft
