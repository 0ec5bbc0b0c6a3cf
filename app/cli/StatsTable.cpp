#include "StatsTable.h"

#include <weft/AtomicFile.h>
#include <weft/FrameStats.h>

namespace weft::cli {

void StatsTable::record(const Simulation& simulation, int frame) {
    rows_.push_back(statsCsvRow(frame, measureFrame(simulation)));
}

void StatsTable::write(const std::filesystem::path& file) const {
    std::string text = statsCsvHeader() + "\n";
    for (const std::string& row : rows_) text += row + "\n";
    writeFileAtomically(file, text);
}

}  // namespace weft::cli
