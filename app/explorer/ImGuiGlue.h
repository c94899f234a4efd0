#pragma once
// Dear ImGui set-up shared by the window (GLFW platform backend) and headless (no platform
// backend: display size and time are set by hand) modes.
#include "InputQueue.h"

#include <vector>

struct GLFWwindow;

namespace explorer {

// Creates the ImGui context and the OpenGL3 renderer backend; WINDOW may be null (headless).
// The GLFW backend installs no callbacks: the window's input comes through an InputQueue.
// Throws std::runtime_error.
void imguiInit(GLFWwindow* window);
// STATE and EVENTS (may be null): the input queue's state after this frame's events and the
// events themselves (wheel, keys, characters), given to ImGui in place of the states the
// GLFW backend polls (which lose a press and release within one frame).
void imguiNewFrame(GLFWwindow* window, int width, int height, float dt, const InputState* state = nullptr,
                   const std::vector<InputEvent>* events = nullptr);
void imguiRender();
void imguiShutdown(GLFWwindow* window);

}  // namespace explorer
