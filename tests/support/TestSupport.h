#pragma once
// Shared helpers for the QtTest suite.

#include <weft/Registry.h>

#include <QString>
#include <QStringList>
#include <memory>
#include <string>

namespace weft::test {

// tests/data/<name>
std::string dataPath(const std::string& name);
// <source>/scenes/<name>
std::string scenePath(const std::string& name);

// A registry with the standard plugins of this build loaded (lib/weft/plugins).
std::unique_ptr<Registry> standardRegistry();
// One standard registry shared by a whole test program, loaded on first use.
Registry& plugins();

struct CliResult {
    int exitCode = -1;
    QString out;
    QString err;
};
// Runs the weft executable of this build with the arguments; waits up to timeoutMs.
CliResult runCli(const QStringList& arguments, int timeoutMs = 120000);

}  // namespace weft::test
