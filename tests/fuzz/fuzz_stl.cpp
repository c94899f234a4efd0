// libFuzzer target: .stl files through loadControlMesh (readPolygonSoup + validateControlMesh).
#include "FuzzMeshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::fuzzMeshFile(".stl", data, size);
}
