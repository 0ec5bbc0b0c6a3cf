#include "TestSupport.h"

#include <QProcess>

namespace weft::test {

std::string dataPath(const std::string& name) {
    return std::string(WEFT_TEST_DATA_DIR) + "/" + name;
}

std::string scenePath(const std::string& name) {
    return std::string(WEFT_SOURCE_DIR) + "/scenes/" + name;
}

std::unique_ptr<Registry> standardRegistry() {
    auto registry = std::make_unique<Registry>();
    registry->loadDirectories({Registry::builtinPluginDirectory()});
    return registry;
}

Registry& plugins() {
    static const std::unique_ptr<Registry> registry = standardRegistry();
    return *registry;
}

CliResult runCli(const QStringList& arguments, int timeoutMs) {
    QProcess process;
    process.start(QString::fromUtf8(WEFT_CLI_PATH), arguments);
    CliResult result;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        result.err = "timed out";
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

}  // namespace weft::test
