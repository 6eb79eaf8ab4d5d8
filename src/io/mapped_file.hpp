// A file's bytes in memory for a reader to walk without copying: mapped read-only (mmap, its
// pages faulted in at once), or read into memory where the file cannot be mapped.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace facet::io {

class MappedFile {
  public:
    // `size`: the file's size, as the caller found it. Throws facet::Error naming the file when
    // it cannot be read whole.
    MappedFile(const std::string& path, std::uintmax_t size);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::string_view bytes() const { return {data_, size_}; }

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    void* mapped_ = nullptr;  // when mapped
    std::string copy_;        // when read
};

}  // namespace facet::io
