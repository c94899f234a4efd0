// Input not lost in slow frames (issue 23, item 3): press/release pairs that arrive within one
// frame are handed out over the following frames, so that Dear ImGui 1.86 (which reads button
// states once a frame) sees every click, and the 3D view picks at the position of the click.
#include "Contexts.h"
#include "Explorer.h"
#include "ImGuiGlue.h"
#include "InputQueue.h"

#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>

using namespace explorer;
namespace fs = std::filesystem;

namespace {

// Six clicks (press and release) and a key press with its release, all within one frame.
void slowFrame(InputQueue& q, double x, double y) {
    q.cursor(x, y);
    for (int i = 0; i < 6; ++i) {
        q.mouseButton(0, true, 0, -1, -1);
        q.mouseButton(0, false, 0, -1, -1);
    }
    q.key(GLFW_KEY_F, true, 0);
    q.key(GLFW_KEY_F, false, 0);
}

}  // namespace

TEST(InputQueue, PressAndReleaseOfOneFrameAreDeliveredInLaterFramesNoneLost) {
    InputQueue q;
    slowFrame(q, 10, 20);
    int presses = 0, releases = 0, keyPresses = 0, frames = 0;
    while (!q.empty() && frames < 100) {
        const auto events = q.takeFrame();
        ++frames;
        ASSERT_FALSE(events.empty()) << "every frame takes at least one event";
        int changes = 0;
        for (const InputEvent& e : events) {
            if (e.kind == InputEvent::Kind::MouseButton) {
                ++changes;
                (e.down ? presses : releases)++;
                EXPECT_EQ(e.x, 10) << "the button event has the cursor position of its time";
                EXPECT_EQ(e.y, 20);
            }
            if (e.kind == InputEvent::Kind::Key && e.down) ++keyPresses;
        }
        EXPECT_LE(changes, 1) << "one state change of the button per frame (frame " << frames << ")";
    }
    EXPECT_EQ(presses, 6);
    EXPECT_EQ(releases, 6);
    EXPECT_EQ(keyPresses, 1);
    EXPECT_FALSE(q.state().mouseDown[0]);
}

TEST(InputQueue, AMoveAfterAPressWaitsForTheNextFrame) {
    InputQueue q;
    q.cursor(5, 5);
    q.mouseButton(0, true, 0, -1, -1);
    q.cursor(50, 50);  // the drag
    const auto first = q.takeFrame();
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(q.state().x, 5) << "the press is judged where it happened";
    EXPECT_TRUE(q.state().mouseDown[0]);
    const auto second = q.takeFrame();
    ASSERT_EQ(second.size(), 1u);
    EXPECT_EQ(q.state().x, 50);
}

// Through Dear ImGui itself: a button clicked six times within one slow frame counts six.
TEST(InputQueue, ImGuiSeesEveryClickOfASlowFrame) {
    HeadlessContext gl(64, 64);
    imguiInit(nullptr);
    InputQueue q;
    int clicks = 0;
    auto frame = [&] {
        const auto events = q.takeFrame();
        imguiNewFrame(nullptr, 400, 300, 1.0f / 60.0f, &q.state(), &events);
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(200, 100));
        ImGui::Begin("w", nullptr, ImGuiWindowFlags_NoDecoration);
        ImGui::SetCursorPos(ImVec2(10, 10));
        if (ImGui::Button("click me", ImVec2(120, 40))) ++clicks;
        ImGui::End();
        ImGui::EndFrame();
    };
    frame();  // the window exists before the clicks
    frame();
    slowFrame(q, 50, 30);  // on the button
    for (int i = 0; i < 40 && !q.empty(); ++i) frame();
    frame();
    EXPECT_EQ(clicks, 6);
    imguiShutdown(nullptr);
}

// In the 3D view: two clicks in one slow frame each pick, at the click's own position (the
// cursor has gone elsewhere by the time the frame reads input).
TEST(InputQueue, ClicksInTheViewPickAtTheirPosition) {
    HeadlessContext gl(64, 64);
    const fs::path dir = fs::path(SCREENSHOT_OUT_DIR);
    fs::create_directories(dir);
    const fs::path mesh = dir / "input-cuboid.obj";
    medialoop::writeObj(mesh.string(), medialoop::makeCuboid(2, 1, 1));
    ExplorerOptions o;
    o.meshPath = mesh.string();
    o.params.level = 3;
    o.params.computeSampling = false;
    o.params.useCache = false;
    o.displayLevel = 4;
    Explorer app(o);
    app.showUi = false;
    app.initGl();
    app.runPipeline(true);
    app.syncWithModel();
    const int w = 400, h = 300;
    InputQueue q;
    q.cursor(200, 150);  // the centre: on the cuboid
    q.mouseButton(0, true, 0, -1, -1);
    q.mouseButton(0, false, 0, -1, -1);
    q.cursor(2, 2);  // a corner: background
    q.mouseButton(0, true, 0, -1, -1);
    q.mouseButton(0, false, 0, -1, -1);
    q.cursor(200, 150);
    std::vector<int> picks;
    for (int i = 0; i < 20 && !q.empty(); ++i)
        for (const InputEvent& e : q.takeFrame()) {
            app.handleInput(e, false, false, 1.0f, 1.0f, w, h);
            if (e.kind == InputEvent::Kind::MouseButton && !e.down) picks.push_back(app.scene.pickedVertex());
        }
    ASSERT_EQ(picks.size(), 2u);
    EXPECT_GE(picks[0], 0) << "the click on the surface picked";
    EXPECT_EQ(picks[1], -1) << "the click on the background cleared the pick";
}
