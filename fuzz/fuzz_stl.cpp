// libFuzzer harness: loadMesh on a .stl file.
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    facet::fuzz::loadExpectingAtMostAnError(facet::fuzz::writeInput("input.stl", data, size));
    return 0;
}
