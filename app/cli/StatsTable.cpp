#include "StatsTable.h"

#include <weft/AtomicFile.h>
#include <weft/Stats.h>

#include <cstdio>

namespace weft::cli {

double potentialEnergy(const Simulation& simulation) {
    double energy = 0;
    for (const auto& force : simulation.scene().forces)
        if (force->enabled())
            if (const auto e = force->potentialEnergy(simulation.cloth())) energy += *e;
    return energy;
}

void StatsTable::record(const Simulation& simulation, int frame) {
    const ClothStats stats = measure(simulation.cloth());
    char row[320];
    std::snprintf(row, sizeof row, "%d,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%.9g", frame,
                  static_cast<long long>(simulation.steps()), simulation.time(),
                  stats.kineticEnergy, potentialEnergy(simulation), stats.maxStrain,
                  stats.meanAbsStrain, stats.tornSprings, stats.lowestY);
    rows_.emplace_back(row);
}

void StatsTable::write(const std::filesystem::path& file) const {
    std::string text = "frame,step,time,kinetic_energy,potential_energy,max_strain,mean_abs_strain,"
                       "torn_springs,lowest_y\n";
    for (const std::string& row : rows_) text += row + "\n";
    writeFileAtomically(file, text);
}

}  // namespace weft::cli
