#pragma once
// Headless render target: a framebuffer object of any size, multisampled when asked
// (--msaa N), resolved with glBlitFramebuffer into a single-sample one before readback. The
// OSMesa buffer itself is never sampled, so one context renders every size of a batch.
#include "Gl.h"

#include <vector>

namespace explorer {

class OffscreenTarget {
public:
    // SAMPLES 0 or 1: single-sampled; more is clamped to GL_MAX_SAMPLES (samples() says what
    // was granted). Needs a current context; throws std::runtime_error if incomplete.
    OffscreenTarget(int width, int height, int samples);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    void bind() const;  // draw into it (GL_FRAMEBUFFER)
    // Resolves the multisampled buffer (if any) and reads RGBA8 rows top to bottom. KEEP_ALPHA
    // false makes every pixel opaque; true un-premultiplies the colour (the transparent
    // background is cleared to (0, 0, 0, 0) and blending accumulates premultiplied colour),
    // so that the PNG's straight alpha composites like the render.
    std::vector<unsigned char> read(bool keepAlpha);
    int samples() const { return samples_; }
    int width() const { return w_; }
    int height() const { return h_; }

private:
    int w_, h_, samples_ = 0;
    GLuint msFbo_ = 0, msColor_ = 0, msDepth_ = 0;  // multisampled, when samples_ > 1
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;        // single-sampled: drawn into or resolved to
};

}  // namespace explorer
