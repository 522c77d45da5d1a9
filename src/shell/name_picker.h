// The arcade name entry: a row of letter slots edited with a stick or four
// buttons (up/down change the letter under the cursor, ok/right accept it,
// left/back step back), ending on the END symbol or when the row is full.
// Pure logic: the menu draws slots(), cursor() and glyph().
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shell/menu_input.h"

namespace shell {

class name_picker {
public:
    // The letters offered, in order; then the two symbols.
    static constexpr std::string_view alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 .-";
    static constexpr char delete_symbol = '<';  // deletes the previous letter
    static constexpr char end_symbol = '>';     // finishes the name

    explicit name_picker(std::size_t max_length = 8);

    void press(menu_key key);

    bool done() const { return done_; }
    // The name so far (the accepted letters, trailing spaces removed).
    std::string name() const;
    std::size_t cursor() const { return accepted_.size(); }
    // What the slot under the cursor shows: a letter or one of the symbols.
    char glyph() const;
    std::size_t max_length() const { return max_length_; }

private:
    std::size_t glyph_count() const { return alphabet.size() + 2; }
    void accept();

    std::size_t max_length_;
    std::string accepted_;
    std::size_t choice_ = 0;  // index into alphabet, then delete, then end
    bool done_ = false;
};

}  // namespace shell
