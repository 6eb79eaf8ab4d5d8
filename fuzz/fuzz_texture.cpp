// libFuzzer harness: decodeTexture on PNG and JPEG bytes (an image a model embeds, or one beside
// it), and the mipmaps made from what decodes. Images over 1024 a side are refused before they
// are decoded, so that a header claiming 16384² (which facet would decode, 1 GiB) stays within
// libFuzzer's memory limit.
#include <facet/error.hpp>
#include <facet/texture.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto texture = facet::decodeTexture({data, size}, "input", 1024);
        if (texture->levels.back().width != 1 || texture->levels.back().height != 1)
            __builtin_trap();
    } catch (const facet::Error&) {
    }
    return 0;
}
