#pragma once
#include <string>
#include <vector>

namespace explorer {

// Reads the bound framebuffer (W x H, RGBA8), rows top to bottom; opaque, or with KEEPALPHA
// its alpha kept and the colour un-premultiplied (the renderer blends premultiplied).
std::vector<unsigned char> readFramebuffer(int w, int h, bool keepAlpha = false);
// PNG bytes through stb_image_write.
std::string encodePng(int w, int h, const std::vector<unsigned char>& rgba);
// The PNG written atomically (medialoop/base/AtomicFile.h); throws with the reason on failure.
void writePng(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba);

}  // namespace explorer
