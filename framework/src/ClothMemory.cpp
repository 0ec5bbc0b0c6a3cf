// How much memory a cloth takes, so that a grid too large for the machine is refused with its
// size before anything is allocated, rather than ending in std::bad_alloc or the OOM killer
// halfway through the build.

#include <weft/ClothBuilder.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace weft {

namespace {

bool generates(const SpringClassSpec& springClass) {
    return springClass.enabled && springClass.stiffness > 0;
}

}  // namespace

double gridClothBytes(const GridSpec& grid, const ClothSpec& spec) {
    // In double: rows * cols of a refused grid may not fit any integer type worth using.
    const double r = std::max(grid.rows, 0), c = std::max(grid.cols, 0);
    const double particles = r * c;
    const double cells = std::max(r - 1, 0.0) * std::max(c - 1, 0.0);
    double springs = double(spec.springList.size());
    if (generates(spec.structural)) springs += r * std::max(c - 1, 0.0) + c * std::max(r - 1, 0.0);
    if (generates(spec.shear)) springs += 2 * cells;
    if (generates(spec.bend)) springs += r * std::max(c - 2, 0.0) + c * std::max(r - 2, 0.0);
    const double triangles = 2 * cells;

    // Cloth.h: x, v, force, restX (Vec3), uv (Vec2), mass, invMass (Real) per particle;
    // i, j (Index), restLength, stiffness, damping (Real), kind (1 byte) per spring.
    const double perParticle = 4 * sizeof(Vec3) + sizeof(Vec2) + 2 * sizeof(Real);
    const double perSpring = 2 * sizeof(Index) + 3 * sizeof(Real) + sizeof(SpringKind);
    const double perTriangle = 3 * sizeof(Index);
    const double cloth = particles * perParticle + springs * perSpring + triangles * perTriangle;
    // The running cloth and its initial copy, plus the masses' two per-particle doubles.
    return 2 * cloth + particles * 2 * sizeof(double);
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

}  // namespace weft
