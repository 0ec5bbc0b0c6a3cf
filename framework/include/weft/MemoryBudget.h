#pragma once
// What this process may allocate, and the refusal of a build that would need more: a cloth,
// a mesh collider or a frame cache too large for the machine is refused before anything is
// allocated, with its estimate, rather than ending in std::bad_alloc or the OOM killer.

#include <string>

namespace weft {

// The memory this process may use: physical memory, or less under an address-space limit, a
// container's memory limit (cgroup v2, as under Slurm), or the environment variable
// WEFT_MEMORY_LIMIT (bytes, or a number with K, M, G or T for KiB, MiB, GiB, TiB), which caps
// it further (a shared machine, or a test).
double availableMemoryBytes();

// WEFT_MEMORY_LIMIT's value read as bytes; 0 when unset, not a positive size, or unreadable.
double memoryLimitFromText(const std::string& text);

// "512 B", "1.5 KiB", "1.56 PiB".
std::string formatBytes(double bytes);

// Throws BuildError(key, "WHAT would need about X of memory (N bytes); this machine has Y")
// when `neededBytes` is more than `availableBytes`.
void requireMemory(const std::string& key, const std::string& what, double neededBytes,
                   double availableBytes = availableMemoryBytes());

}  // namespace weft
