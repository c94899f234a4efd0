// The panel's layout (issue 23, item 8): it spans the window's height again after the window
// was shrunk and restored (it stayed short and hid Run), and unticking a layer does not move
// the rows below it (the inner MA's colouring row vanished under the mouse).
#include "Contexts.h"
#include "Explorer.h"
#include "ImGuiGlue.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

namespace {

ImGuiWindow* panelFrame(explorer::Explorer& app, int w, int h) {
    explorer::imguiNewFrame(nullptr, w, h, 1.0f / 60.0f);
    app.drawPanel(w, h);
    ImGui::EndFrame();
    return ImGui::FindWindowByName("medialoop explorer");
}

struct PanelLayout : ::testing::Test {
    explorer::HeadlessContext gl{64, 64};
    explorer::Explorer app{explorer::ExplorerOptions{}};
    void SetUp() override {
        app.opt.hideTimings = true;
        explorer::imguiInit(nullptr);
    }
    void TearDown() override { explorer::imguiShutdown(nullptr); }
};

}  // namespace

TEST_F(PanelLayout, PanelSpansTheWindowAgainAfterShrinkingAndRestoring) {
    for (int i = 0; i < 3; ++i) panelFrame(app, 1280, 800);
    ImGuiWindow* win = panelFrame(app, 1280, 800);
    ASSERT_TRUE(win);
    EXPECT_FLOAT_EQ(win->Size.y, 800 - 16);
    for (int i = 0; i < 3; ++i) win = panelFrame(app, 700, 450);
    EXPECT_FLOAT_EQ(win->Size.y, 450 - 16);
    for (int i = 0; i < 3; ++i) win = panelFrame(app, 1280, 800);
    EXPECT_FLOAT_EQ(win->Size.y, 800 - 16) << "the panel stayed short after the window was restored";
}

TEST_F(PanelLayout, UntickingALayerKeepsTheRowsBelowInPlace) {
    auto contentHeight = [&] {
        ImGuiWindow* win = nullptr;
        for (int i = 0; i < 3; ++i) win = panelFrame(app, 1280, 800);
        return win ? win->ContentSize.y : -1.0f;
    };
    for (const char* key : {"ma-inner", "ma-outer", "slice-3d"}) {
        app.scene.find(key)->visible = true;
        const float on = contentHeight();
        app.scene.find(key)->visible = false;
        const float off = contentHeight();
        EXPECT_GT(on, 0);
        EXPECT_FLOAT_EQ(on, off) << key << ": the panel's rows moved when the layer was unticked";
    }
}
