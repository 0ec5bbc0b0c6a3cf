#pragma once
// Running part of a test in a child process, under conditions the test process must not take
// on itself: as an unprivileged user (the suite runs as root, whom file permissions do not
// bind, so a read-only folder is only read-only to someone else), or with a file size limit
// (RLIMIT_FSIZE: writes past it fail with EFBIG, a full disk for real).

#include "TestSupport.h"

#include <QStringList>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace weft::test {

struct ChildLimits {
    // When the test runs as root: setgroups/setgid/setuid to nobody (65534) first. Otherwise
    // the child keeps the test's user, whom a chmod already binds.
    bool unprivileged = false;
    // RLIMIT_FSIZE in bytes; SIGXFSZ is ignored so that the write fails with EFBIG instead of
    // killing the child.
    std::optional<std::uint64_t> fileSizeLimit;
};

struct ChildResult {
    bool exited = false;  // ended by _exit/exit, not by a signal
    int exitCode = -1;
    std::string report;  // what the body returned: empty when everything held
    long maxRssKb = 0;   // the child's peak resident memory
};

// Forks; the child applies the limits and runs body, which returns an empty string when every
// check held, else what went wrong (no QtTest macros there: they would report in the child).
// The child leaves with _exit, so nothing of the parent's state is torn down twice.
ChildResult runInChild(const ChildLimits& limits, const std::function<std::string()>& body);

// The weft executable of this build, run in a child under the limits; stdout and stderr are
// captured. maxRssKb gets the child's peak resident memory.
CliResult runCliInChild(const QStringList& arguments, const ChildLimits& limits,
                        long* maxRssKb = nullptr);

// True when the current process runs as root.
bool runningAsRoot();

}  // namespace weft::test
