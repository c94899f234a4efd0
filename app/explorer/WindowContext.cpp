#include "Contexts.h"

#include "Gl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>

namespace explorer {

namespace {
void glfwError(int code, const char* msg) { (void)code, (void)msg; }
}  // namespace

WindowContext::WindowContext(int width, int height, const std::string& title, bool vsync, int msaaSamples) {
    glfwSetErrorCallback(glfwError);
    if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (no display? use --headless)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, msaaSamples);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw std::runtime_error("cannot create a GLFW window with an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(vsync ? 1 : 0);
    if (!loadGl(reinterpret_cast<GlProcLoader>(glfwGetProcAddress))) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw std::runtime_error("glad cannot load OpenGL 3.3 through glfwGetProcAddress");
    }
}

WindowContext::~WindowContext() {
    setGlAlive(false);
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool WindowContext::shouldClose() const { return glfwWindowShouldClose(window_); }
void WindowContext::swap() { glfwSwapBuffers(window_); }
void WindowContext::framebufferSize(int& w, int& h) const { glfwGetFramebufferSize(window_, &w, &h); }

std::string WindowContext::glInfo() const {
    return std::string("GLFW: ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace explorer
