#include "ChildProcess.h"

#include <QFile>
#include <QTemporaryDir>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace weft::test {

namespace {

constexpr uid_t kNobody = 65534;

// In the child: empty string, or why the limits could not be applied.
std::string applyLimits(const ChildLimits& limits) {
    if (limits.fileSizeLimit) {
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit{};
        limit.rlim_cur = limit.rlim_max = rlim_t(*limits.fileSizeLimit);
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
            return std::string("setrlimit(RLIMIT_FSIZE): ") + std::strerror(errno);
    }
    if (limits.unprivileged && ::geteuid() == 0) {
        if (::setgroups(0, nullptr) != 0 || ::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)
            return std::string("dropping to uid 65534: ") + std::strerror(errno);
        if (::geteuid() != kNobody || ::getegid() != kNobody)
            return "still privileged after setuid";
    }
    return {};
}

void writeAll(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n <= 0) {
            if (n < 0 && errno == EINTR) continue;
            return;
        }
        done += std::size_t(n);
    }
}

std::string readAll(int fd) {
    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return text;
        text.append(buffer, std::size_t(n));
    }
}

}  // namespace

bool runningAsRoot() { return ::geteuid() == 0; }

ChildResult runInChild(const ChildLimits& limits, const std::function<std::string()>& body) {
    ChildResult result;
    int channel[2];
    if (::pipe(channel) != 0) {
        result.report = "pipe failed";
        return result;
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        result.report = "fork failed";
        return result;
    }
    if (pid == 0) {
        ::close(channel[0]);
        std::string report = applyLimits(limits);
        if (report.empty()) {
            try {
                report = body();
            } catch (const std::exception& e) {
                report = std::string("the body threw: ") + e.what();
            } catch (...) {
                report = "the body threw";
            }
        }
        writeAll(channel[1], report);
        ::close(channel[1]);
        ::_exit(report.empty() ? 0 : 1);
    }
    ::close(channel[1]);
    result.report = readAll(channel[0]);
    ::close(channel[0]);
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    result.exited = WIFEXITED(status);
    result.exitCode = result.exited ? WEXITSTATUS(status) : -1;
    result.maxRssKb = usage.ru_maxrss;
    if (!result.exited && result.report.empty())
        result.report = "the child died of signal " + std::to_string(WTERMSIG(status));
    return result;
}

CliResult runCliInChild(const QStringList& arguments, const ChildLimits& limits, long* maxRssKb) {
    CliResult cli;
    // Captured in files of a folder that the child may write even when unprivileged.
    QTemporaryDir capture;
    QFile::setPermissions(capture.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                              QFile::ReadOther | QFile::WriteOther |
                                              QFile::ExeOther);
    const std::string out = capture.filePath("out").toStdString();
    const std::string err = capture.filePath("err").toStdString();
    std::vector<std::string> args{WEFT_CLI_PATH};
    for (const QString& a : arguments) args.push_back(a.toStdString());

    const ChildResult child = runInChild(limits, [&]() -> std::string {
        const int outFd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        const int errFd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (outFd < 0 || errFd < 0) return "cannot open the capture files";
        ::dup2(outFd, STDOUT_FILENO);
        ::dup2(errFd, STDERR_FILENO);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        return std::string("execv failed: ") + std::strerror(errno);
    });
    if (!child.report.empty() && child.exitCode != 0 && !QFile::exists(capture.filePath("out"))) {
        cli.err = QString::fromStdString(child.report);
        return cli;
    }
    cli.exitCode = child.exitCode;
    if (maxRssKb) *maxRssKb = child.maxRssKb;
    QFile outFile(capture.filePath("out")), errFile(capture.filePath("err"));
    if (outFile.open(QIODevice::ReadOnly)) cli.out = QString::fromUtf8(outFile.readAll());
    if (errFile.open(QIODevice::ReadOnly)) cli.err = QString::fromUtf8(errFile.readAll());
    if (!child.report.empty()) cli.err += QString::fromStdString(child.report);
    return cli;
}

}  // namespace weft::test
