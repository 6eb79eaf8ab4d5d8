// libFuzzer harness: loadMesh on an OBJ and its MTL. The input is the OBJ, a zero byte, then the
// MTL; the OBJ names the MTL first ("mtllib input.mtl"), so that mutations of either reach
// Assimp's MTL reader (a texture statement before any newmtl once crashed it).
#include <algorithm>
#include <string>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::uint8_t* split = std::find(data, data + size, std::uint8_t(0));
    const std::uint8_t* mtl = split == data + size ? split : split + 1;
    facet::fuzz::writeInput("input.mtl", mtl, std::size_t(data + size - mtl));
    std::string obj = "mtllib input.mtl\n";
    obj.append(reinterpret_cast<const char*>(data), std::size_t(split - data));
    facet::fuzz::loadExpectingAtMostAnError(facet::fuzz::writeInput(
        "input.obj", reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size()));
    return 0;
}
