// A frame as terminal cells: two pixels per cell with the upper half block
// (U+2580: foreground = top pixel, background = bottom pixel), in 24-bit or
// 256-colour SGR, writing only the cells that changed since the last frame.
//
// Pure: produces the bytes; platform/term.cpp sends them to the tty.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/canvas.h"

namespace term {

enum class color_mode { truecolor, palette256 };

// The xterm 256-colour index nearest to 0x00RRGGBB: the 6x6x6 cube
// (16..231, levels 0,95,135,175,215,255) or the grey ramp (232..255,
// 8+10k), whichever is closer in squared RGB distance.
std::uint8_t palette_index(std::uint32_t rgb);

// The colour the xterm palette gives index `i` (16..255; 0..15 as xterm's defaults).
std::uint32_t palette_rgb(std::uint8_t i);

class screen_encoder {
public:
    // A terminal of `cols` x `rows` cells whose contents are unknown: the
    // next encode() redraws every cell.
    void reset(int cols, int rows);

    int cols() const { return cols_; }
    int rows() const { return rows_; }

    // Appends to `out` the bytes that make the terminal show `frame`, which
    // must be cols() x 2*rows() pixels. Returns how many cells were written
    // (0 and nothing appended when nothing changed).
    int encode(const render::image_view& frame, color_mode mode, std::string& out);

private:
    struct pen {
        std::uint32_t fg = ~0u;
        std::uint32_t bg = ~0u;
    };
    void move_to(int row, int col, std::string& out);
    void put_cell(std::uint32_t top, std::uint32_t bottom, color_mode mode, std::string& out);

    int cols_ = 0;
    int rows_ = 0;
    std::vector<std::uint64_t> shown_;  // per cell: top << 32 | bottom, ~0 unknown
    pen pen_;
    int cursor_row_ = -1;
    int cursor_col_ = -1;
};

}  // namespace term
