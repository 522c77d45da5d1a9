// Text layout for the shell's screens (see layout.h).
#include "app/layout.h"

#include <algorithm>

#include "render/font.h"

namespace app {
namespace {

const render::font& font() { return render::builtin_font(); }

// The body scale: one glyph pixel per 300 screen rows (the font is 20 rows
// high, so 15 lines fit any screen), but never so large that fewer than 32
// glyphs fit across, which is what 320x240 offers at scale 1.
int body_scale(int width, int height)
{
    int by_height = height / 300;
    int by_width = width / (32 * font().width());
    return std::max(1, std::min(by_height, by_width));
}

}  // namespace

layout::layout(render::painter& p)
    : painter_(p), width_(p.target().width), height_(p.target().height), scale_(body_scale(width_, height_)),
      line_(font().height() * scale_ + scale_ * 2), margin_(std::max(2, width_ / 40))
{
    if (compact()) line_ = font().height() + 1;
}

int layout::columns(int text_scale) const
{
    int s = text_scale > 0 ? text_scale : scale_;
    return std::max(1, (width_ - 2 * margin_) / (font().width() * s));
}

int layout::text(int x, int y, std::string_view s, std::uint32_t rgb, int text_scale) const
{
    int sc = text_scale > 0 ? text_scale : scale_;
    int room = std::max(0, (width_ - margin_ - x) / (font().width() * sc));
    if (room == 0) return 0;
    return render::draw_text(painter_, font(), x, y, fit(s, room), {rgb, 255}, sc);
}

void layout::centred(int y, std::string_view s, std::uint32_t rgb, int text_scale) const
{
    int sc = text_scale > 0 ? text_scale : scale_;
    std::string line = fit(s, columns(sc));
    int w = render::text_extent(font(), line, sc).first;
    render::draw_text(painter_, font(), (width_ - w) / 2, y, line, {rgb, 255}, sc);
}

std::vector<std::string> layout::wrap(std::string_view s, int columns)
{
    std::vector<std::string> lines;
    std::size_t cols = static_cast<std::size_t>(std::max(1, columns));
    while (!s.empty()) {
        while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
        if (s.empty()) break;
        std::size_t take = std::min(s.size(), cols);
        if (take < s.size()) {
            std::size_t space = s.substr(0, take + 1).rfind(' ');
            if (space != std::string_view::npos && space > 0) take = space;
        }
        lines.emplace_back(s.substr(0, take));
        s.remove_prefix(take);
    }
    return lines;
}

std::string layout::fit(std::string_view s, int columns)
{
    std::size_t cols = static_cast<std::size_t>(std::max(0, columns));
    if (s.size() <= cols) return std::string(s);
    if (cols <= 3) return std::string(s.substr(0, cols));
    return std::string(s.substr(0, cols - 3)) + "...";
}

std::vector<std::string> layout::wrap_with_tail(std::string_view s, std::string_view tail, int columns, int lines)
{
    std::vector<std::string> out = wrap(s, columns);
    std::size_t room = static_cast<std::size_t>(std::max(0, lines - 1));
    if (out.size() > room) {
        out.resize(room);
        // "..." marks the cut, after the last word kept or over its end.
        if (!out.empty()) out.back() = fit(out.back() + "...", columns);
    }
    if (lines > 0) out.push_back(fit(tail, columns));
    return out;
}

int layout::heading_scale(std::string_view title) const
{
    int big = scale_ * 2;
    return compact() || columns(big) < static_cast<int>(title.size()) ? scale_ : big;
}

int layout::body_top(std::string_view title) const
{
    int y = (compact() ? 0 : line_ / 2) + font().height() * heading_scale(title) + (compact() ? 0 : scale_ * 4);
    return y + (compact() ? 2 : line_ / 2);
}

int layout::heading(std::string_view title) const
{
    int big = heading_scale(title);
    int y = compact() ? 0 : line_ / 2;
    centred(y, title, palette::accent, big);
    y += font().height() * big + (compact() ? 0 : scale_ * 4);
    painter_.fill_rect(margin_, y, width_ - 2 * margin_, std::max(1, scale_), {palette::dim, 255});
    return body_top(title);
}

void layout::footer(std::string_view hint) const
{
    if (!compact()) centred(height_ - line_, hint, palette::dim);
}

void layout::menu(int y, const std::vector<std::string>& items, std::size_t cursor) const
{
    int room = std::max(1, (height_ - y - (compact() ? 0 : line_)) / line_);
    std::size_t shown = static_cast<std::size_t>(room), first = 0;
    if (items.size() > shown && cursor >= shown / 2) first = std::min(cursor - shown / 2, items.size() - shown);
    for (std::size_t i = first; i < items.size() && i < first + shown; ++i, y += line_) {
        bool at = i == cursor;
        if (at) painter_.fill_rect(margin_, y - scale_, width_ - 2 * margin_, line_, {palette::highlight, 255});
        text(margin_ + (compact() ? 0 : font().width() * scale_), y, (at ? ">" : " ") + items[i], at ? palette::accent : palette::text);
    }
}

}  // namespace app
