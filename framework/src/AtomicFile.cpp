#include <weft/AtomicFile.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace weft {

void writeFileAtomically(const std::filesystem::path& file, const std::string& content) {
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
    std::string pattern = (folder / ("." + file.filename().string() + ".XXXXXX")).string();
    auto failure = [&](const std::string& what) {
        return std::runtime_error("cannot write " + file.string() + ": " + what + ": " +
                                  std::strerror(errno));
    };
    const int fd = mkstemp(pattern.data());
    if (fd < 0) throw failure("cannot create a temporary file in " + folder.string());
    std::size_t written = 0;
    while (written < content.size()) {
        const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const auto error = failure("write failed");
            ::close(fd);
            ::unlink(pattern.c_str());
            throw error;
        }
        written += std::size_t(n);
    }
    // mkstemp creates the file 0600; a saved scene or export is an ordinary file.
    ::fchmod(fd, 0644);
    // Closed whether or not the flush worked: a failed fsync must not leak the descriptor.
    const int flushErrno = ::fsync(fd) == 0 ? 0 : errno;
    const int closeErrno = ::close(fd) == 0 ? 0 : errno;
    if (flushErrno != 0 || closeErrno != 0) {
        errno = flushErrno != 0 ? flushErrno : closeErrno;
        const auto error = failure("flush failed");
        ::unlink(pattern.c_str());
        throw error;
    }
    if (std::rename(pattern.c_str(), file.c_str()) != 0) {
        const auto error = failure("rename failed");
        ::unlink(pattern.c_str());
        throw error;
    }
}

}  // namespace weft
