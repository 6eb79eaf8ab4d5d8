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

OutputFile::OutputFile(const std::string& path) : path_(path) {
    if (path == "-") {
        fd_ = STDOUT_FILENO;
        return;
    }
    namespace fs = std::filesystem;
    target_ = fileWrittenFor(path).string();
    std::error_code ec;
    if (fs::is_directory(target_, ec)) throw Error(path, "is a directory");
    struct stat existing {};
    const bool replaces = ::stat(target_.c_str(), &existing) == 0;
    if (replaces && ::access(target_.c_str(), W_OK) != 0)
        throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
    if (replaces && !S_ISREG(existing.st_mode)) {
        // A device or a pipe (/dev/null, /dev/stdout): written into, never renamed over.
        fd_ = ::open(target_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd_ < 0) throw Error(path, std::string("cannot be written: ") + std::strerror(errno));
        return;
    }
    const fs::path target(target_);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // A hidden name beside the target: ".NAME.XXXXXX".
    std::string hidden = target.filename().string();
    hidden.insert(hidden.begin(), '.');
    hidden.append(".XXXXXX");
    temporary_ = (folder / hidden).string();
    fd_ = ::mkstemp(temporary_.data());
    if (fd_ < 0) throw Error(path, std::string("cannot be created: ") + std::strerror(errno));
    if (replaces) {
        // As root, a replaced file of another user's stays theirs; anyone else cannot give a
        // file away, and the file stays the writer's.
        const bool ownerKept = ::fchown(fd_, existing.st_uid, existing.st_gid) == 0;
        (void)ownerKept;
        ::fchmod(fd_, existing.st_mode & 07777);
    } else {
        ::fchmod(fd_, newFileMode());
    }
}

OutputFile::~OutputFile() {
    if (fd_ >= 0 && fd_ != STDOUT_FILENO) ::close(fd_);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());  // never committed
}

void OutputFile::write(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    const std::string name = fd_ == STDOUT_FILENO ? "standard output" : path_;
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd_, bytes + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(name, std::string("cannot be written: ") + std::strerror(errno));
        done += std::size_t(n);
    }
}

void OutputFile::commit() {
    if (temporary_.empty()) return;  // standard output or a device: written as it went
    if (::fsync(fd_) != 0)
        throw Error(path_, std::string("cannot be written: ") + std::strerror(errno));
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) throw Error(path_, std::string("cannot be written: ") + std::strerror(errno));
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
        throw Error(path_, std::string("cannot be written: ") + std::strerror(errno));
    temporary_.clear();
}

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    OutputFile file(path);
    file.write(bytes.data(), bytes.size());
    file.commit();
}

}  // namespace facet
