#include "Screenshot.h"

#include "Gl.h"
#include "medialoop/base/AtomicFile.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace explorer {

std::vector<unsigned char> readFramebuffer(int w, int h, bool keepAlpha) {
    std::vector<unsigned char> px(std::size_t(w) * std::size_t(h) * 4);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    // GL rows are bottom-up.
    const std::size_t row = std::size_t(w) * 4;
    std::vector<unsigned char> tmp(row);
    for (int y = 0; y < h / 2; ++y) {
        unsigned char* a = px.data() + std::size_t(y) * row;
        unsigned char* b = px.data() + std::size_t(h - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    for (std::size_t i = 0; i < px.size(); i += 4) {
        const int a = px[i + 3];
        if (!keepAlpha) px[i + 3] = 255;  // opaque PNG
        if (!keepAlpha || a == 0 || a == 255) continue;
        for (int c = 0; c < 3; ++c) px[i + std::size_t(c)] = (unsigned char)std::min(255, (px[i + std::size_t(c)] * 255 + a / 2) / a);
    }
    return px;
}

std::string encodePng(int w, int h, const std::vector<unsigned char>& rgba) {
    // In memory: stb's file writer does not check its fwrite, so a full disk gave a truncated
    // PNG and success; the atomic writer checks every byte and publishes the file whole.
    std::string png;
    auto append = [](void* to, void* data, int size) { static_cast<std::string*>(to)->append(static_cast<const char*>(data), std::size_t(size)); };
    if (!stbi_write_png_to_func(append, &png, w, h, 4, rgba.data(), w * 4)) throw std::runtime_error("cannot encode a PNG");
    return png;
}

void writePng(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba) {
    medialoop::writeTextFile(path, encodePng(w, h, rgba));
}

}  // namespace explorer
