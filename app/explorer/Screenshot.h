#pragma once
#include <string>
#include <vector>

namespace explorer {

// Reads the current framebuffer (W x H, RGBA8), rows top to bottom.
std::vector<unsigned char> readFramebuffer(int w, int h);
// PNG through stb_image_write; throws std::runtime_error on failure.
void writePng(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba);

}  // namespace explorer
