// libFuzzer harness: loadMesh on glTF 2.0, as text (.gltf) or binary (.glb): the extension is
// .glb when the input starts with GLB's magic.
#include <cstring>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    facet::fuzz::loadExpectingAtMostAnError(
        facet::fuzz::writeInput(binary ? "input.glb" : "input.gltf", data, size));
    return 0;
}
