#include <weft/MemoryBudget.h>

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace weft {

double memoryLimitFromText(const std::string& text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [rest, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || !(value > 0) || !std::isfinite(value)) return 0;
    if (rest == end) return value;
    if (rest + 1 != end) return 0;
    switch (*rest) {
    case 'K':
    case 'k': return value * 1024.0;
    case 'M':
    case 'm': return value * 1024.0 * 1024.0;
    case 'G':
    case 'g': return value * 1024.0 * 1024.0 * 1024.0;
    case 'T':
    case 't': return value * 1024.0 * 1024.0 * 1024.0 * 1024.0;
    default: return 0;
    }
}

double availableMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    double available = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : HUGE_VAL;
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        available = std::min(available, double(limit.rlim_cur));
    // A container's memory limit (cgroup v2): "max" or a number of bytes.
    std::ifstream cgroup("/sys/fs/cgroup/memory.max");
    std::string text;
    if (cgroup >> text && text != "max") {
        char* end = nullptr;
        const double bytes = std::strtod(text.c_str(), &end);
        if (end && *end == '\0' && bytes > 0) available = std::min(available, bytes);
    }
    if (const char* cap = std::getenv("WEFT_MEMORY_LIMIT"))
        if (const double bytes = memoryLimitFromText(cap); bytes > 0)
            available = std::min(available, bytes);
    return available;
}

std::string formatBytes(double bytes) {
    static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB", "ZiB"};
    std::size_t unit = 0;
    while (bytes >= 1024 && unit + 1 < std::size(kUnits)) {
        bytes /= 1024;
        ++unit;
    }
    char text[48];
    if (unit == 0)
        std::snprintf(text, sizeof text, "%.0f B", bytes);
    else
        std::snprintf(text, sizeof text, "%.3g %s", bytes, kUnits[unit]);
    return text;
}

void requireMemory(const std::string& key, const std::string& what, double neededBytes,
                   double availableBytes) {
    if (neededBytes <= availableBytes) return;
    std::ostringstream text;
    text << what << " would need about " << formatBytes(neededBytes) << " of memory (" << std::fixed
         << std::setprecision(0) << neededBytes << " bytes); this machine has "
         << formatBytes(availableBytes);
    throw BuildError(key, text.str());
}

}  // namespace weft
