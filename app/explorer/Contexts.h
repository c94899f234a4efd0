#pragma once
// The two GL back ends. Both end with a current OpenGL 3.3 core context and glad loaded
// through that context's own proc-address function.
#include <string>
#include <vector>

struct GLFWwindow;

namespace explorer {

// OSMesa (Mesa's software rasteriser), no display needed; renders into a client buffer.
class HeadlessContext {
public:
    HeadlessContext(int width, int height);  // throws std::runtime_error
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    std::string glInfo() const;

private:
    void* ctx_ = nullptr;  // OSMesaContext
    std::vector<unsigned char> buffer_;
};

// A GLFW window with an OpenGL 3.3 core context.
class WindowContext {
public:
    WindowContext(int width, int height, const std::string& title, bool vsync, int msaaSamples);  // throws
    ~WindowContext();
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;
    GLFWwindow* window() const { return window_; }
    bool shouldClose() const;
    void swap();
    void framebufferSize(int& w, int& h) const;
    std::string glInfo() const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace explorer
