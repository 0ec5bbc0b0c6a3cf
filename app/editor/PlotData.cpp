#include "PlotData.h"

#include <weft/AtomicFile.h>

#include <cstdio>

namespace weft::editor {

QString PlotData::name(Quantity q) {
    switch (q) {
    case Kinetic: return QStringLiteral("kinetic energy");
    case Potential: return QStringLiteral("potential energy");
    case Total: return QStringLiteral("total energy");
    case MaxStrain: return QStringLiteral("max strain");
    case MeanStrain: return QStringLiteral("mean strain");
    case TornSprings: return QStringLiteral("torn springs");
    case StepsPerSecond: return QStringLiteral("steps per second");
    case QuantityCount: break;
    }
    return {};
}

QString PlotData::shortName(Quantity q) {
    switch (q) {
    case Kinetic: return QStringLiteral("kinetic");
    case Potential: return QStringLiteral("potential");
    case Total: return QStringLiteral("total");
    case MaxStrain: return QStringLiteral("max");
    case MeanStrain: return QStringLiteral("mean");
    default: return name(q);
    }
}

QString PlotData::unit(Quantity q) {
    switch (q) {
    case Kinetic:
    case Potential:
    case Total: return QStringLiteral("J");
    case MaxStrain:
    case MeanStrain: return QStringLiteral("%");
    case StepsPerSecond: return QStringLiteral("steps/s");
    default: return {};
    }
}

double PlotData::value(int row, Quantity q) const {
    const Row& r = rows_[std::size_t(row)];
    switch (q) {
    case Kinetic: return r.stats.kineticEnergy;
    case Potential: return r.stats.potentialEnergy;
    case Total: return r.stats.totalEnergy();
    case MaxStrain: return 100.0 * r.stats.maxStrain;
    case MeanStrain: return 100.0 * r.stats.meanAbsStrain;
    case TornSprings: return double(r.stats.tornSprings);
    case StepsPerSecond: return r.stepsPerSecond;
    case QuantityCount: break;
    }
    return 0;
}

bool PlotData::update(const FrameCache& cache) {
    const std::uint64_t revision = cache.revision();
    int first = int(rows_.size());
    if (revision != revision_) {
        rows_.clear();
        first = 0;
        revision_ = revision;
    }
    const std::vector<CachedFrame> frames = cache.frames(first);
    dropped_ = cache.droppedFrames();
    for (const CachedFrame& frame : frames) rows_.push_back({frame.stats, frame.stepsPerSecond});
    return first == 0 || !frames.empty();
}

void PlotData::clear() {
    rows_.clear();
    revision_ = ~std::uint64_t(0);
    dropped_ = 0;
}

QString PlotData::csv() const {
    std::string text = statsCsvHeader() + ",total_energy,steps_per_second\n";
    for (std::size_t r = 0; r < rows_.size(); ++r) {
        char extra[96];
        std::snprintf(extra, sizeof extra, ",%.9g,%.9g\n", rows_[r].stats.totalEnergy(),
                      rows_[r].stepsPerSecond);
        text += statsCsvRow(dropped_ + int(r), rows_[r].stats) + extra;
    }
    return QString::fromStdString(text);
}

bool PlotData::writeCsv(const QString& path, QString* error) const {
    try {
        writeFileAtomically(path.toStdString(), csv().toStdString());
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

}  // namespace weft::editor
