#include "InputQueue.h"

#include <set>

namespace explorer {

void InputQueue::push(InputEvent e) {
    if (e.kind == InputEvent::Kind::CursorPos) {
        pushedX_ = e.x, pushedY_ = e.y;
        pushedCursor_ = true;
    } else if (e.kind == InputEvent::Kind::MouseButton && pushedCursor_) {
        e.x = pushedX_, e.y = pushedY_;
    }
    events_.push_back(e);
}

void InputQueue::mouseButton(int button, bool down, int mods, double x, double y) {
    InputEvent e;
    e.kind = InputEvent::Kind::MouseButton;
    e.code = button, e.down = down, e.mods = mods, e.x = x, e.y = y;
    push(e);
}

void InputQueue::cursor(double x, double y) {
    InputEvent e;
    e.kind = InputEvent::Kind::CursorPos;
    e.x = x, e.y = y;
    push(e);
}

void InputQueue::scroll(double dx, double dy) {
    InputEvent e;
    e.kind = InputEvent::Kind::Scroll;
    e.x = dx, e.y = dy;
    push(e);
}

void InputQueue::key(int key, bool down, int mods) {
    InputEvent e;
    e.kind = InputEvent::Kind::Key;
    e.code = key, e.down = down, e.mods = mods;
    push(e);
}

void InputQueue::character(unsigned int codepoint) {
    InputEvent e;
    e.kind = InputEvent::Kind::Char;
    e.codepoint = codepoint;
    push(e);
}

std::vector<InputEvent> InputQueue::takeFrame() {
    std::vector<InputEvent> out;
    std::set<int> buttonsChanged, keysChanged;
    bool moved = false, wheeled = false, typed = false;
    while (!events_.empty()) {
        const InputEvent& e = events_.front();
        bool stop = false;
        switch (e.kind) {
            case InputEvent::Kind::CursorPos:
                // A move after a press in the same frame would let the press be judged (UI or
                // 3D view) at the moved position.
                stop = !buttonsChanged.empty() || wheeled || !keysChanged.empty() || typed;
                break;
            case InputEvent::Kind::MouseButton: {
                const bool changes = e.code >= 0 && e.code < InputState::kButtons && state_.mouseDown[e.code] != e.down;
                stop = (changes && buttonsChanged.count(e.code)) || wheeled;
                break;
            }
            case InputEvent::Kind::Scroll: stop = moved || !buttonsChanged.empty(); break;
            case InputEvent::Kind::Key: stop = keysChanged.count(e.code) > 0 || !buttonsChanged.empty(); break;
            case InputEvent::Kind::Char: stop = !keysChanged.empty() || !buttonsChanged.empty() || moved || wheeled; break;
        }
        // A frame takes at least one event, so the queue always drains.
        if (stop && !out.empty()) break;
        switch (e.kind) {
            case InputEvent::Kind::CursorPos:
                state_.x = e.x, state_.y = e.y;
                moved = true;
                break;
            case InputEvent::Kind::MouseButton:
                if (e.code >= 0 && e.code < InputState::kButtons && state_.mouseDown[e.code] != e.down) {
                    state_.mouseDown[e.code] = e.down;
                    buttonsChanged.insert(e.code);
                }
                if (state_.x < 0) state_.x = e.x, state_.y = e.y;
                break;
            case InputEvent::Kind::Scroll: wheeled = true; break;
            case InputEvent::Kind::Key: keysChanged.insert(e.code); break;
            case InputEvent::Kind::Char: typed = true; break;
        }
        out.push_back(e);
        events_.pop_front();
    }
    return out;
}

}  // namespace explorer
