// Output files appear whole or not at all: the bytes go to a temporary file in the same folder
// (so the rename cannot cross file systems), which is flushed and then renamed over the target.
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

}  // namespace

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (path == "-") {
        writeAll(STDOUT_FILENO, bytes, "standard output");
        return;
    }
    namespace fs = std::filesystem;
    const fs::path target(path);
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw Error(path, "is a directory");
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
        ::fchmod(fd, 0644);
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
    if (std::rename(pattern.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(pattern.c_str());
        throw Error(path, std::string("cannot be written: ") + std::strerror(saved));
    }
}

}  // namespace facet
