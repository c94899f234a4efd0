#include "ImGuiGlue.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace explorer {

void imguiInit(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // layout is not persisted: the same panel every start (and test)
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 3.0f;
    if (window && !ImGui_ImplGlfw_InitForOpenGL(window, true))
        throw std::runtime_error("ImGui GLFW backend failed to initialise");
    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
        throw std::runtime_error("ImGui OpenGL3 backend failed to initialise");
}

void imguiNewFrame(GLFWwindow* window, int width, int height, float dt) {
    ImGui_ImplOpenGL3_NewFrame();
    if (window) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = dt > 0 ? dt : 1.0f / 60.0f;
    }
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
