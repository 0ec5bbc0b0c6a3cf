#pragma once
// The rows that `weft run --stats FILE.csv` writes: one per exported frame, measured and
// formatted by libweft (FrameStats.h), as the editor's plots are.

#include <weft/Simulation.h>

#include <filesystem>
#include <string>
#include <vector>

namespace weft::cli {

class StatsTable {
public:
    // Measures the simulation as it is now and keeps a row.
    void record(const Simulation& simulation, int frame);
    // Writes the header and every row atomically; throws std::runtime_error naming the file.
    void write(const std::filesystem::path& file) const;
    bool empty() const { return rows_.empty(); }

private:
    std::vector<std::string> rows_;
};

}  // namespace weft::cli
