#pragma once
// Dear ImGui set-up shared by the window (GLFW platform backend) and headless (no platform
// backend: display size and time are set by hand) modes.
struct GLFWwindow;

namespace explorer {

// Creates the ImGui context and the OpenGL3 renderer backend; WINDOW may be null (headless).
// Throws std::runtime_error.
void imguiInit(GLFWwindow* window);
void imguiNewFrame(GLFWwindow* window, int width, int height, float dt);
void imguiRender();
void imguiShutdown(GLFWwindow* window);

}  // namespace explorer
