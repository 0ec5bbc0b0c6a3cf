#include "BenchReport.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace weft::cli {

double BenchResult::msPerStep() const {
    return steps > 0 ? 1000.0 * wallSeconds / double(steps) : 0.0;
}

double BenchResult::particleStepsPerSecond() const {
    return wallSeconds > 0 ? double(particles) * double(steps) / wallSeconds : 0.0;
}

double BenchResult::wallPerSimulatedSecond() const {
    return simulatedSeconds > 0 ? wallSeconds / simulatedSeconds : 0.0;
}

std::string compactScientific(double value, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*e", digits, value);
    // "4.00e+07" -> "4.00e7"
    std::string s = text;
    const auto e = s.find('e');
    if (e == std::string::npos) return s;
    const int exponent = std::atoi(s.c_str() + e + 1);
    return s.substr(0, e) + "e" + std::to_string(exponent);
}

namespace {

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string general(double value, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    return text;
}

}  // namespace

std::string benchLine(const BenchResult& r) {
    std::ostringstream out;
    out << "bench scene=" << r.scene << " integrator=" << r.integrator << " threads=" << r.threads
        << " particles=" << r.particles << " springs=" << r.springs << " steps=" << r.steps
        << " sim_s=" << general(r.simulatedSeconds, 6) << " wall_s=" << fixed(r.wallSeconds, 3)
        << " ms_per_step=" << general(r.msPerStep(), 3)
        << " particle_steps_per_s=" << compactScientific(r.particleStepsPerSecond(), 2)
        << " max_strain=" << general(r.maxStrain, 3)
        << " mean_abs_strain=" << general(r.meanAbsStrain, 3)
        << " wall_per_sim_s=" << general(r.wallPerSimulatedSecond(), 3)
        << " intersecting_pairs=" << r.intersectingPairs;
    if (r.energyKept) out << " energy_kept=" << general(*r.energyKept, 3);
    return out.str();
}

std::string benchTable(const std::vector<BenchResult>& results) {
    const std::vector<std::string> header = {"scene",    "integrator", "threads",    "particles",
                                             "springs",  "steps",      "sim s",      "wall s",
                                             "wall/sim", "ms/step",    "p-steps/s",  "ns/p-step",
                                             "speed-up", "cost x",     "max strain", "mean strain",
                                             "pairs",    "energy kept"};
    std::vector<std::vector<std::string>> rows;
    for (const BenchResult& r : results) {
        const double nsPerParticleStep =
            r.particleStepsPerSecond() > 0 ? 1e9 / r.particleStepsPerSecond() : 0;
        // Same scene and integrator on one thread, and for drape-N the smallest drape of
        // this integrator at this thread count; "-" when that case was not run, and for a
        // scene file, which has no sizes to compare.
        std::string speedUp = "-", cost = "-";
        const BenchResult* smallest = nullptr;
        for (const BenchResult& o : results) {
            if (o.integrator != r.integrator) continue;
            if (o.scene == r.scene && o.threads == 1 && r.wallSeconds > 0)
                speedUp = fixed(o.wallSeconds / r.wallSeconds, 2);
            if (r.drape && o.drape && o.threads == r.threads &&
                (!smallest || o.particles < smallest->particles))
                smallest = &o;
        }
        if (smallest && smallest->particleStepsPerSecond() > 0 && r.particleStepsPerSecond() > 0)
            cost = fixed(smallest->particleStepsPerSecond() / r.particleStepsPerSecond(), 2);
        rows.push_back({r.scene, r.integrator, std::to_string(r.threads),
                        std::to_string(r.particles), std::to_string(r.springs),
                        std::to_string(r.steps), general(r.simulatedSeconds, 6),
                        fixed(r.wallSeconds, 3), general(r.wallPerSimulatedSecond(), 3),
                        general(r.msPerStep(), 3), compactScientific(r.particleStepsPerSecond(), 2),
                        general(nsPerParticleStep, 3), speedUp, cost, general(r.maxStrain, 3),
                        general(r.meanAbsStrain, 3), std::to_string(r.intersectingPairs),
                        r.energyKept ? general(*r.energyKept, 3) : "-"});
    }
    std::vector<std::size_t> width(header.size());
    for (std::size_t c = 0; c < header.size(); ++c) width[c] = header[c].size();
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            // Names left-aligned, figures right-aligned.
            if (c < 2)
                out << std::left << std::setw(int(width[c])) << cells[c];
            else
                out << std::right << std::setw(int(width[c])) << cells[c];
            out << (c + 1 < cells.size() ? "  " : "\n");
        }
    };
    line(header);
    for (const auto& row : rows) line(row);
    return out.str();
}

}  // namespace weft::cli
