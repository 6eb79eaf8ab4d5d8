#include "io/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include <facet/error.hpp>

namespace facet::io {

MappedFile::MappedFile(const std::string& path, std::uintmax_t size) : size_(std::size_t(size)) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    // Mapped only as long as the file is now (past its end a mapping's pages fault).
    if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && size_ > 0 &&
        std::uintmax_t(st.st_size) == size) {
        // MAP_POPULATE: the pages faulted in by one call, not one fault at a time as read.
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p != MAP_FAILED) mapped_ = p, data_ = static_cast<const char*>(p);
    }
    if (fd >= 0) ::close(fd);
    if (mapped_) return;
    std::ifstream in(path, std::ios::binary);
    copy_.resize(size_);
    if (!in.read(copy_.data(), std::streamsize(copy_.size()))) throw Error(path, "cannot be read");
    data_ = copy_.data();
}

MappedFile::~MappedFile() {
    if (mapped_) ::munmap(mapped_, size_);
}

}  // namespace facet::io
