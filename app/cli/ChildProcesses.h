#pragma once
// Starting processes and waiting for them, for the sweep's runs (each a `weft sweep --index`
// of its own, so that a run that crashes takes only itself down) and for `sbatch`.

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace weft::cli {

// This executable, to start again for each run.
std::filesystem::path currentExecutable();

// Starts `program` (found on PATH when it has no '/') with the arguments, its stdout and
// stderr appended to `log`. Returns the process id, or nothing (errno says why).
std::optional<pid_t> startProcess(const std::string& program, const std::vector<std::string>& args,
                                  const std::filesystem::path& log);

struct Ended {
    pid_t pid = 0;
    bool exited = false;  // by exit(), not by a signal
    int code = 0;         // the exit code, or the signal
};
// Waits for any child to end.
std::optional<Ended> waitForChild();

// Runs a program to its end, capturing its stdout; nothing when it could not start.
struct Captured {
    Ended ended;
    std::string out;
};
std::optional<Captured> runAndCapture(const std::string& program,
                                      const std::vector<std::string>& args);

// The processors this process may run on (its affinity mask, which Slurm and containers set).
int availableProcessors();

}  // namespace weft::cli
