// Output files appear whole or not at all: the bytes go to a temporary file in the same folder
// (so the rename cannot cross file systems), which is flushed and then renamed over the target.
// The rename must not do what writing into the file would not: a symbolic link is written
// through (its target replaced, the link kept), a file the user may not write is refused, and
// a file replaced keeps its mode (and, where the writer may give it, its owner).
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace facet {
namespace {

void writeAll(int fd, const std::vector<std::uint8_t>& bytes, const std::string& name) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(name, std::string("cannot be written: ") + std::strerror(errno));
        done += std::size_t(n);
    }
}

// Where writing to `path` writes: the file at the end of its chain of symbolic links (a link
// to nothing yet included).
std::filesystem::path fileWrittenFor(const std::string& path) {
    namespace fs = std::filesystem;
    fs::path at(path);
    std::error_code ec;
    for (int hops = 0; fs::is_symlink(fs::symlink_status(at, ec)); ++hops) {
        if (hops == 40) throw Error(path, "cannot be written: too many levels of symbolic links");
        const fs::path next = fs::read_symlink(at, ec);
        if (ec) throw Error(path, "cannot be written: " + ec.message());
        at = next.is_absolute() ? next : at.parent_path() / next;
    }
    return at;
}

// The mode a new file gets from open(): 0666 less the umask (read where it is kept, as
// umask() cannot be asked without changing it for every thread).
mode_t newFileMode() {
    std::FILE* status = std::fopen("/proc/self/status", "r");
    unsigned mask = 022;
    if (status) {
        char line[256];
        while (std::fgets(line, sizeof line, status))
            if (std::sscanf(line, "Umask: %o", &mask) == 1) break;
        std::fclose(status);
    }
    return mode_t(0666 & ~mask);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (path == "-") {
        writeAll(STDOUT_FILENO, bytes, "standard output");
        return;
    }
    namespace fs = std::filesystem;
    const fs::path target = fileWrittenFor(path);
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw Error(path, "is a directory");
    struct stat existing {};
    const bool replaces = ::stat(target.c_str(), &existing) == 0;
    if (replaces && ::access(target.c_str(), W_OK) != 0)
        throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
    if (replaces && !S_ISREG(existing.st_mode)) {
        // A device or a pipe (/dev/null, /dev/stdout): written into, never renamed over.
        const int fd = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0) throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
        try {
            writeAll(fd, bytes, path);
        } catch (...) {
            ::close(fd);
            throw;
        }
        ::close(fd);
        return;
    }
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // A hidden name beside the target: ".NAME.XXXXXX".
    std::string hidden = target.filename().string();
    hidden.insert(hidden.begin(), '.');
    hidden.append(".XXXXXX");
    std::string pattern = (folder / hidden).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) throw Error(path, std::string("cannot be created: ") + std::strerror(errno));
    try {
        writeAll(fd, bytes, path);
        if (::fsync(fd) != 0)
            throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
        if (replaces) {
            // As root, a replaced file of another user's stays theirs; anyone else cannot
            // give a file away, and the file stays the writer's.
            const bool ownerKept = ::fchown(fd, existing.st_uid, existing.st_gid) == 0;
            (void)ownerKept;
            ::fchmod(fd, existing.st_mode & 07777);
        } else {
            ::fchmod(fd, newFileMode());
        }
    } catch (...) {
        ::close(fd);
        ::unlink(pattern.c_str());
        throw;
    }
    if (::close(fd) != 0) {
        const int saved = errno;
        ::unlink(pattern.c_str());
        throw Error(path, std::string("cannot be written: ") + std::strerror(saved));
    }
    if (std::rename(pattern.c_str(), target.c_str()) != 0) {
        const int saved = errno;
        ::unlink(pattern.c_str());
        throw Error(path, std::string("cannot be written: ") + std::strerror(saved));
    }
}

}  // namespace facet
