// The letter picker's state machine (see name_picker.h).
#include "shell/name_picker.h"

#include <algorithm>

namespace shell {

name_picker::name_picker(std::size_t max_length) : max_length_(std::max<std::size_t>(1, max_length)) {}

char name_picker::glyph() const
{
    if (choice_ < alphabet.size()) return alphabet[choice_];
    return choice_ == alphabet.size() ? delete_symbol : end_symbol;
}

std::string name_picker::name() const
{
    std::string n = accepted_;
    while (!n.empty() && n.back() == ' ') n.pop_back();
    return n;
}

// Accepting a letter moves to a fresh slot that starts on the same letter
// (quick to enter "AAA"); the symbols act instead of being stored. An empty
// name cannot be finished, so END then does nothing; a full row of blanks
// waits for a delete.
void name_picker::accept()
{
    char g = glyph();
    if (g == end_symbol) {
        done_ = !name().empty();
        return;
    }
    if (g == delete_symbol) {
        if (!accepted_.empty()) accepted_.pop_back();
        return;
    }
    if (accepted_.size() == max_length_) return;  // full: only delete and end act
    accepted_.push_back(g);
    if (accepted_.size() == max_length_) done_ = !name().empty();
}

void name_picker::press(menu_key key)
{
    if (done_) return;
    switch (key) {
    case menu_key::up: choice_ = (choice_ + 1) % glyph_count(); break;
    case menu_key::down: choice_ = (choice_ + glyph_count() - 1) % glyph_count(); break;
    case menu_key::ok:
    case menu_key::right: accept(); break;
    case menu_key::left:
    case menu_key::back:
        if (!accepted_.empty()) {
            choice_ = alphabet.find(accepted_.back());
            accepted_.pop_back();
        }
        break;
    }
}

}  // namespace shell
