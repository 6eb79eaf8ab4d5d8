// Whether two PNG files hold the same image: the same size and the same RGBA pixels once
// decoded by libspng (their bytes may differ: filters and compression are the encoder's choice).
// Exit 0 when they do, 1 when not (printing how many pixels differ and by at most how much), 2
// when one cannot be read. Built and run by scripts/compare_outputs.sh.
#include <spng.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

namespace {

bool decode(const char* path, std::vector<unsigned char>& pixels, spng_ihdr& header) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(0), spng_ctx_free);
    std::size_t size = 0;
    if (bytes.empty() || spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()) ||
        spng_get_ihdr(ctx.get(), &header) ||
        spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size))
        return false;
    pixels.resize(size);
    return spng_decode_image(ctx.get(), pixels.data(), size, SPNG_FMT_RGBA8, 0) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: png_same_pixels A.png B.png\n");
        return 2;
    }
    std::vector<unsigned char> a, b;
    spng_ihdr ha{}, hb{};
    if (!decode(argv[1], a, ha) || !decode(argv[2], b, hb)) return 2;
    if (ha.width != hb.width || ha.height != hb.height) {
        std::printf("sizes differ: %ux%u against %ux%u\n", ha.width, ha.height, hb.width,
                    hb.height);
        return 1;
    }
    std::size_t differing = 0;
    int largest = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        int most = 0;
        for (std::size_t k = 0; k < 4; ++k) most = std::max(most, std::abs(a[i + k] - b[i + k]));
        differing += most > 0;
        largest = std::max(largest, most);
    }
    if (differing == 0) return 0;
    std::printf("%zu of %zu pixels differ, by at most %d/255\n", differing, a.size() / 4, largest);
    return 1;
}
