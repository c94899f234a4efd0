#pragma once
// Window input as a queue of events (issue 23: at ~1 s a frame, 3 of 6 clicks were lost).
// GLFW's callbacks only push; once a frame the main loop takes the events of one frame and
// hands them to Dear ImGui and to the explorer in order. Dear ImGui 1.86 (Debian's) reads
// the mouse and keys as states once a frame, so a press and its release within one slow
// frame were one state, or none: takeFrame() stops before an event that would change a
// button or key already changed in this frame, and before a move after a button change,
// leaving the rest for the next frames (the trickling of Dear ImGui 1.87's input queue).
// Every event also carries the cursor position at its time, not at the time of the poll.
#include <deque>
#include <vector>

namespace explorer {

struct InputEvent {
    enum class Kind { MouseButton, CursorPos, Scroll, Key, Char };
    Kind kind = Kind::CursorPos;
    int code = 0;       // mouse button (0 left, 1 right, 2 middle) or GLFW key
    bool down = false;  // press (or key repeat); false: release
    int mods = 0;       // GLFW modifier bits
    double x = 0, y = 0;  // cursor position in window coordinates (Scroll: the offsets)
    unsigned int codepoint = 0;  // Char
};

// The input state after the events delivered so far.
struct InputState {
    static constexpr int kButtons = 5;
    bool mouseDown[kButtons] = {};
    double x = -1, y = -1;  // cursor (window coordinates); -1: not seen yet
};

class InputQueue {
public:
    // From the GLFW callbacks. A button event's position is the last cursor event's (GLFW's
    // button callback has none, and glfwGetCursorPos at poll time is where the mouse is by
    // then); X, Y are used only when no cursor event was seen yet.
    void push(InputEvent e);
    void mouseButton(int button, bool down, int mods, double x, double y);
    void cursor(double x, double y);
    void scroll(double dx, double dy);
    void key(int key, bool down, int mods);
    void character(unsigned int codepoint);

    // The next frame's events, in order (see the file comment); the state is updated by them.
    std::vector<InputEvent> takeFrame();
    bool empty() const { return events_.empty(); }
    std::size_t size() const { return events_.size(); }
    const InputState& state() const { return state_; }

private:
    std::deque<InputEvent> events_;
    InputState state_;
    double pushedX_ = -1, pushedY_ = -1;  // last cursor position pushed
    bool pushedCursor_ = false;
};

}  // namespace explorer
