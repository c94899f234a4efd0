#include "ImGuiGlue.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace explorer {

void imguiInit(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // layout is not persisted: the same panel every start (and test)
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 3.0f;
    if (window && !ImGui_ImplGlfw_InitForOpenGL(window, false))
        throw std::runtime_error("ImGui GLFW backend failed to initialise");
    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
        throw std::runtime_error("ImGui OpenGL3 backend failed to initialise");
}

namespace {

// After the backend's NewFrame, which set the mouse from glfwGetCursorPos/glfwGetMouseButton.
void feedInput(ImGuiIO& io, const InputState* state, const std::vector<InputEvent>* events) {
    if (state) {
        if (state->x >= 0) io.MousePos = ImVec2(float(state->x), float(state->y));
        for (int i = 0; i < InputState::kButtons; ++i) io.MouseDown[i] = state->mouseDown[i];
    }
    if (!events) return;
    for (const InputEvent& e : *events) {
        switch (e.kind) {
            case InputEvent::Kind::Scroll:
                io.MouseWheelH += float(e.x);
                io.MouseWheel += float(e.y);
                break;
            case InputEvent::Kind::Key:
                if (e.code >= 0 && e.code < int(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[e.code] = e.down;
                break;
            case InputEvent::Kind::Char: io.AddInputCharacter(e.codepoint); break;
            default: break;
        }
    }
    // As the GLFW backend's key callback: modifiers from the keys' own states.
    auto down = [&](int k) { return k < int(IM_ARRAYSIZE(io.KeysDown)) && io.KeysDown[k]; };
    io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = down(GLFW_KEY_LEFT_ALT) || down(GLFW_KEY_RIGHT_ALT);
    io.KeySuper = down(GLFW_KEY_LEFT_SUPER) || down(GLFW_KEY_RIGHT_SUPER);
}

}  // namespace

void imguiNewFrame(GLFWwindow* window, int width, int height, float dt, const InputState* state,
                   const std::vector<InputEvent>* events) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (window) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = dt > 0 ? dt : 1.0f / 60.0f;
    }
    feedInput(io, state, events);
    ImGui::NewFrame();
}

void imguiRender() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void imguiShutdown(GLFWwindow* window) {
    ImGui_ImplOpenGL3_Shutdown();
    if (window) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

}  // namespace explorer
