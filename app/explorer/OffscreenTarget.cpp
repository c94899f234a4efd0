#include "OffscreenTarget.h"
#include "Screenshot.h"

#include "Contexts.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace explorer {

namespace {

void attach(GLuint fbo, GLuint& color, GLuint& depth, int w, int h, int samples) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("offscreen framebuffer " + std::to_string(w) + "x" + std::to_string(h) +
                                 (samples > 1 ? " with " + std::to_string(samples) + " samples" : std::string()) +
                                 " is incomplete (status " + std::to_string(status) + ")");
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples) : w_(width), h_(height) {
    if (samples > 1) {
        GLint maxSamples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        samples_ = std::min(samples, int(maxSamples));
        if (samples_ <= 1) samples_ = 0;
    }
    glGenFramebuffers(1, &fbo_);
    attach(fbo_, color_, depth_, w_, h_, 0);
    if (samples_ > 1) {
        glGenFramebuffers(1, &msFbo_);
        attach(msFbo_, msColor_, msDepth_, w_, h_, samples_);
    }
    bind();
}

OffscreenTarget::~OffscreenTarget() {
    if (!glAlive()) return;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const GLuint rbs[] = {msColor_, msDepth_, color_, depth_};
    for (GLuint rb : rbs)
        if (rb) glDeleteRenderbuffers(1, &rb);
    if (msFbo_) glDeleteFramebuffers(1, &msFbo_);
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
}

void OffscreenTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, msFbo_ ? msFbo_ : fbo_); }

std::vector<unsigned char> OffscreenTarget::read(bool keepAlpha) {
    if (msFbo_) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
        glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    std::vector<unsigned char> px = readFramebuffer(w_, h_, keepAlpha);
    bind();
    return px;
}

}  // namespace explorer
