#include "ReplayControls.h"

#include <imgui.h>

#include <string>

namespace explorer {

bool ReplayClock::due(double stepSeconds) {
    if (!playing) return false;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - lastAdvance).count() < stepSeconds) return false;
    lastAdvance = now;
    return true;
}

void replayControls(const char* id, int step, int lastStep, ReplayClock& clock, const std::function<void(int)>& setStep) {
    const std::string tag = std::string("##") + id;
    if (ImGui::Button(((clock.playing ? "pause" : "play") + tag).c_str())) {
        if (!clock.playing && step >= lastStep) setStep(0);  // play again from the start
        clock.playing = !clock.playing;
        clock.lastAdvance = ReplayClock::Clock::now();
    }
    ImGui::SameLine();
    if (ImGui::Button(("-" + tag).c_str()) && step > 0) setStep(step - 1), clock.playing = false;
    ImGui::SameLine();
    if (ImGui::Button(("+" + tag).c_str()) && step < lastStep) setStep(step + 1), clock.playing = false;
    ImGui::SameLine();
    int k = step;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderInt((tag + "-step").c_str(), &k, 0, lastStep, "step %d")) setStep(k), clock.playing = false;
}

}  // namespace explorer
