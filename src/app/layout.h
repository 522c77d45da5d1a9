// Text layout for the shell's screens: one scale for the built-in font
// chosen from the screen size, so every screen reads the same from 320x240
// to 3840x2160, and helpers that keep text inside the canvas (wrapping,
// cutting long lines, centring).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "render/painter.h"
#include "shell/game.h"

namespace app {

// The palette of every screen.
namespace palette {
inline constexpr std::uint32_t background = shell::frame_background;
inline constexpr std::uint32_t text = 0xd8dce8;
inline constexpr std::uint32_t dim = 0x7d8499;
inline constexpr std::uint32_t accent = 0xffc84a;  // the main star's yellow
inline constexpr std::uint32_t highlight = 0x2a3560;
inline constexpr std::uint32_t warning = 0xff6a5a;
}  // namespace palette

class layout {
public:
    explicit layout(render::painter& p);

    int width() const { return width_; }
    int height() const { return height_; }
    int scale() const { return scale_; }          // body text: font pixels per glyph pixel
    int line_height() const { return line_; }     // body line, with spacing
    int margin() const { return margin_; }
    // Under 240 rows (a terminal of 40 lines has 80) only the essentials
    // are drawn: no subtitles, no key hints, menus scrolled to the cursor.
    bool compact() const { return height_ < 240; }
    int columns(int text_scale) const;            // glyphs that fit between the margins

    // Text at (x, y), cut to fit the width left from x. Returns its width.
    int text(int x, int y, std::string_view s, std::uint32_t rgb, int text_scale = 0) const;
    // Text centred horizontally at row y.
    void centred(int y, std::string_view s, std::uint32_t rgb, int text_scale = 0) const;
    // Wraps s into lines of at most `columns` glyphs, at spaces where it can.
    static std::vector<std::string> wrap(std::string_view s, int columns);
    // Cuts s to `columns` glyphs, ending in "..." when it was longer.
    static std::string fit(std::string_view s, int columns);
    // s wrapped into at most `lines` - 1 lines (the last cut with "..." when
    // more would follow), then `tail` fitted on one line of its own: a
    // note that must always show its last line whatever the text before it.
    static std::vector<std::string> wrap_with_tail(std::string_view s, std::string_view tail, int columns, int lines);

    // A heading at the top; returns the y where the body starts.
    int heading(std::string_view title) const;
    // Where heading(title) would let the body start, without drawing it.
    int body_top(std::string_view title) const;
    // The first row of the footer: body text must end above it.
    int body_bottom() const { return compact() ? height_ : height_ - line_; }
    // A hint line at the bottom (the keys of this screen).
    void footer(std::string_view hint) const;
    // A vertical menu from y; the item under the cursor is highlighted.
    // Only the items that fit above the footer are shown, around the cursor.
    void menu(int y, const std::vector<std::string>& items, std::size_t cursor) const;

    render::painter& painter() const { return painter_; }

private:
    int heading_scale(std::string_view title) const;

    render::painter& painter_;
    int width_, height_, scale_, line_, margin_;
};

// A page of help laid out on this screen: its text wrapped to the width
// and the rows it may use between the heading and the footer.
struct text_block {
    std::vector<std::string> lines;
    int top = 0, bottom = 0;
    bool fits(int line_height) const { return top + static_cast<int>(lines.size()) * line_height <= bottom; }
};
text_block help_body(const layout& l, std::size_t page);

}  // namespace app
