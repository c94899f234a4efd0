// libFuzzer target: the explorer's camera file (explorer::Camera::load, JSON via
// nlohmann::json). Camera.cpp needs glm, nlohmann::json and medialoop_base/mesh only, no GL,
// so it is compiled into this target from app/explorer as it is.
// A camera that loads must also survive what the explorer does next: save it (toJson) and
// load it again, and build its view and projection.
#include "Camera.h"
#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz::scratchDir() + "/camera.json";
    fuzz::writeFile(path, data, size);
    explorer::Camera cam;
    bool loaded = false;
    fuzz::expectOnlyInputErrors("Camera::load", [&] {
        cam.load(path);
        loaded = true;
    });
    if (!loaded) return 0;
    (void)cam.view();
    (void)cam.projection(1.5f);
    explorer::Camera again;
    try {
        again.fromJson(cam.toJson());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz finding: a loaded camera does not load again after toJson: %s\n", e.what());
        std::abort();
    }
    return 0;
}
