#pragma once
// What the plots draw: the frame cache's figures over simulated time, one row per cached
// frame, measured as `weft run --stats` measures them (FrameStats.h), plus the total energy
// and the simulation's steps per second when the frame was made. The CSV export writes
// `weft run --stats`' columns in its format, then those two.

#include "FrameCache.h"

#include <QString>

#include <array>
#include <cstdint>
#include <vector>

namespace weft::editor {

class PlotData {
public:
    enum Quantity {
        Kinetic,
        Potential,
        Total,
        MaxStrain,
        MeanStrain,
        TornSprings,
        StepsPerSecond,
        QuantityCount
    };
    static QString name(Quantity q);       // "kinetic energy", ...
    static QString shortName(Quantity q);  // "kinetic", ... (a chart's legend)
    static QString unit(Quantity q);       // "J", "%", "", "steps/s"

    // Reads the cache's frames: all of them when the cache dropped or discarded frames since
    // the last update, else only those added. Returns whether anything changed.
    bool update(const FrameCache& cache);
    void clear();

    int size() const { return int(rows_.size()); }
    double time(int row) const { return rows_[std::size_t(row)].stats.time; }
    double value(int row, Quantity q) const;
    const FrameStats& stats(int row) const { return rows_[std::size_t(row)].stats; }

    // The header and one line per frame; `frame` is the frame's number since the cache began
    // (frames dropped at the front counted).
    QString csv() const;
    // Writes csv() to a file; false with *error on failure.
    bool writeCsv(const QString& path, QString* error = nullptr) const;

private:
    struct Row {
        FrameStats stats;
        double stepsPerSecond = 0;
    };
    std::vector<Row> rows_;
    std::uint64_t revision_ = ~std::uint64_t(0);
    int dropped_ = 0;
};

}  // namespace weft::editor
