// Half-block cell encoding with per-cell diffing.
#include "term/screen.h"

#include <array>
#include <cstdlib>

namespace term {
namespace {

constexpr std::uint64_t unknown_cell = ~std::uint64_t{0};
constexpr int cube_level[6] = {0, 95, 135, 175, 215, 255};

int red(std::uint32_t c) { return static_cast<int>((c >> 16) & 0xff); }
int green(std::uint32_t c) { return static_cast<int>((c >> 8) & 0xff); }
int blue(std::uint32_t c) { return static_cast<int>(c & 0xff); }

// nearest_step[v]: the cube level (0..5) nearest to channel value v.
constexpr std::array<std::uint8_t, 256> make_nearest_step()
{
    std::array<std::uint8_t, 256> t{};
    for (int v = 0; v < 256; ++v) {
        int best = 0;
        for (int i = 1; i < 6; ++i)
            if ((cube_level[i] > v ? cube_level[i] - v : v - cube_level[i]) <
                (cube_level[best] > v ? cube_level[best] - v : v - cube_level[best]))
                best = i;
        t[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(best);
    }
    return t;
}
constexpr std::array<std::uint8_t, 256> nearest_step = make_nearest_step();

int distance2(std::uint32_t a, std::uint32_t b)
{
    int dr = red(a) - red(b), dg = green(a) - green(b), db = blue(a) - blue(b);
    return dr * dr + dg * dg + db * db;
}

void append_number(std::string& out, unsigned v)
{
    char digits[10];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v != 0);
    while (n > 0)
        out.push_back(digits[--n]);
}

// "38;2;r;g;b" or "38;5;n" (first = 38 for the foreground, 48 background).
void append_color(std::string& out, unsigned first, std::uint32_t c, color_mode mode)
{
    append_number(out, first);
    if (mode == color_mode::truecolor) {
        out += ";2;";
        append_number(out, static_cast<unsigned>(red(c)));
        out.push_back(';');
        append_number(out, static_cast<unsigned>(green(c)));
        out.push_back(';');
        append_number(out, static_cast<unsigned>(blue(c)));
    } else {
        out += ";5;";
        append_number(out, c);
    }
}

constexpr const char* upper_half = "\xe2\x96\x80";
constexpr const char* lower_half = "\xe2\x96\x84";
constexpr const char* full_block = "\xe2\x96\x88";

}  // namespace

std::uint8_t palette_index(std::uint32_t rgb)
{
    int r = nearest_step[static_cast<std::size_t>(red(rgb))], g = nearest_step[static_cast<std::size_t>(green(rgb))],
        b = nearest_step[static_cast<std::size_t>(blue(rgb))];
    auto cube_rgb = static_cast<std::uint32_t>(cube_level[r] << 16 | cube_level[g] << 8 | cube_level[b]);
    int grey_step = ((red(rgb) + green(rgb) + blue(rgb)) / 3 - 3) / 10;
    grey_step = grey_step < 0 ? 0 : grey_step > 23 ? 23 : grey_step;
    auto grey_value = static_cast<std::uint32_t>(8 + 10 * grey_step);
    std::uint32_t grey_rgb = grey_value << 16 | grey_value << 8 | grey_value;
    return distance2(grey_rgb, rgb) < distance2(cube_rgb, rgb) ? static_cast<std::uint8_t>(232 + grey_step)
                                                               : static_cast<std::uint8_t>(16 + 36 * r + 6 * g + b);
}

std::uint32_t palette_rgb(std::uint8_t i)
{
    static constexpr std::uint32_t base16[16] = {0x000000, 0xcd0000, 0x00cd00, 0xcdcd00, 0x0000ee, 0xcd00cd,
                                                 0x00cdcd, 0xe5e5e5, 0x7f7f7f, 0xff0000, 0x00ff00, 0xffff00,
                                                 0x5c5cff, 0xff00ff, 0x00ffff, 0xffffff};
    if (i < 16)
        return base16[i];
    if (i >= 232) {
        auto v = static_cast<std::uint32_t>(8 + 10 * (i - 232));
        return v << 16 | v << 8 | v;
    }
    int k = i - 16;
    auto level = [](int step) { return static_cast<std::uint32_t>(cube_level[step]); };
    return level(k / 36) << 16 | level(k / 6 % 6) << 8 | level(k % 6);
}

void screen_encoder::reset(int cols, int rows)
{
    cols_ = cols > 0 ? cols : 0;
    rows_ = rows > 0 ? rows : 0;
    shown_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), unknown_cell);
    pen_ = pen{};
    cursor_row_ = cursor_col_ = -1;
}

void screen_encoder::move_to(int row, int col, std::string& out)
{
    if (row == cursor_row_ && col == cursor_col_)
        return;
    out += "\x1b[";
    append_number(out, static_cast<unsigned>(row + 1));
    out.push_back(';');
    append_number(out, static_cast<unsigned>(col + 1));
    out.push_back('H');
    cursor_row_ = row;
    cursor_col_ = col;
}

// Picks the glyph that needs the fewest colour changes: a space or a full
// block for a cell of one colour, the upper or lower half block otherwise.
void screen_encoder::put_cell(std::uint32_t top, std::uint32_t bottom, color_mode mode, std::string& out)
{
    const char* glyph = nullptr;
    pen want = pen_;
    if (top == bottom) {
        if (pen_.bg == top) {
            glyph = " ";
        } else if (pen_.fg == top) {
            glyph = full_block;
        } else {
            want.bg = top;
            glyph = " ";
        }
    } else if (pen_.fg == bottom && pen_.bg == top) {
        glyph = lower_half;
    } else {
        want = {top, bottom};
        glyph = upper_half;
    }
    if (want.fg != pen_.fg || want.bg != pen_.bg) {
        out += "\x1b[";
        if (want.fg != pen_.fg)
            append_color(out, 38, want.fg, mode);
        if (want.bg != pen_.bg) {
            if (want.fg != pen_.fg)
                out.push_back(';');
            append_color(out, 48, want.bg, mode);
        }
        out.push_back('m');
        pen_ = want;
    }
    out += glyph;
}

int screen_encoder::encode(const render::image_view& frame, color_mode mode, std::string& out)
{
    if (frame.width != cols_ || frame.height != 2 * rows_)
        return 0;
    auto quantise = [mode](std::uint32_t c) {
        c &= 0xffffff;
        return mode == color_mode::truecolor ? c : palette_index(c);
    };
    int written = 0;
    std::size_t start = out.size();
    out += "\x1b[?2026h";  // synchronized update: the terminal shows the frame whole
    for (int row = 0; row < rows_; ++row) {
        const std::uint32_t* top_row = frame.row(2 * row);
        const std::uint32_t* bottom_row = frame.row(2 * row + 1);
        for (int col = 0; col < cols_; ++col) {
            std::uint32_t top = quantise(top_row[col]), bottom = quantise(bottom_row[col]);
            std::uint64_t cell = std::uint64_t{top} << 32 | bottom;
            std::uint64_t& shown = shown_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                                          static_cast<std::size_t>(col)];
            if (shown == cell)
                continue;
            shown = cell;
            move_to(row, col, out);
            put_cell(top, bottom, mode, out);
            ++written;
            // In the last column the cursor stays put (pending wrap): lose track.
            cursor_col_ = col + 1 < cols_ ? col + 1 : -1;
        }
    }
    if (written == 0)
        out.resize(start);
    else
        out += "\x1b[?2026l";
    return written;
}

}  // namespace term
