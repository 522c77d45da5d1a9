// The terminal sink on a pseudo-terminal: what it writes, decoded back into
// pixels, is the frame; only changed cells are rewritten; resizes are
// followed; the terminal is put back on close.
#include <gtest/gtest.h>

#include <signal.h>
#include <termios.h>

#include <random>

#include "input/action_map.h"
#include "input/term_keys.h"
#include "output_pty.h"
#include "../platform/term.h"

namespace {

using output_test::decoded_screen;
using output_test::pty_pair;

render::canvas random_frame(int w, int h, std::uint32_t seed)
{
    render::canvas c(w, h);
    std::mt19937 rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            c.row(y)[x] = rng() & 0xffffff;
    // Some runs of equal colour, so the space, full- and lower-half glyphs occur.
    for (int x = 0; x < w / 2; ++x)
        c.row(0)[x] = c.row(1)[x] = 0x102030;
    return c;
}

std::unique_ptr<platform::term_sink> open_on(pty_pair& p, term::color_mode colors)
{
    platform::term_options o;
    o.out_fd = p.slave;
    o.in_fd = p.slave;
    o.colors = colors;
    std::string error;
    auto sink = platform::open_term(o, error);
    EXPECT_NE(sink, nullptr) << error;
    return sink;
}

void expect_shows(const decoded_screen& screen, const render::canvas& frame, std::uint32_t (*expected)(std::uint32_t))
{
    int wrong = 0;
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            wrong += screen.pixel(x, y) != expected(frame.row(y)[x]);
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(screen.unknown, 0);
}

std::uint32_t same(std::uint32_t c) { return c; }
std::uint32_t via_palette(std::uint32_t c) { return term::palette_rgb(term::palette_index(c)); }

TEST(OutputTerm, TruecolorFrameDecodesToItsPixelsThenOnlyChangesAreSent)
{
    pty_pair p(23, 9);
    ASSERT_TRUE(p.ok);
    p.start_reading();
    auto sink = open_on(p, term::color_mode::truecolor);
    ASSERT_NE(sink, nullptr);
    host::video_mode m = sink->mode();
    ASSERT_EQ(m.width, 23);
    ASSERT_EQ(m.height, 18);

    render::canvas frame = random_frame(m.width, m.height, 7);
    sink->present(frame.view());
    decoded_screen screen(23, 9);
    screen.feed(p.take());
    expect_shows(screen, frame, same);
    EXPECT_EQ(screen.glyphs, 23 * 9);

    // Three pixels in two cells change: exactly those two cells are sent.
    frame.row(4)[5] ^= 0x800000;
    frame.row(5)[5] ^= 0x008000;
    frame.row(17)[22] = 0;
    sink->present(frame.view());
    screen.feed(p.take());
    expect_shows(screen, frame, same);
    EXPECT_EQ(screen.glyphs, 2);

    // An unchanged frame sends nothing at all.
    sink->present(frame.view());
    EXPECT_EQ(p.take(), "");
}

// The bytes of a frame are all taken, however late the reading side gets to
// them (a test machine under load): the reader is held up while the frame is
// written and for 100 ms after.
TEST(OutputTerm, FrameIsTakenWholeWhenTheReaderIsHeldUp)
{
    pty_pair p(23, 9);
    ASSERT_TRUE(p.ok);
    p.start_reading();
    auto sink = open_on(p, term::color_mode::truecolor);
    ASSERT_NE(sink, nullptr);
    p.take();
    render::canvas frame = random_frame(23, 18, 11);
    p.hold_reader(true);
    std::thread release([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        p.hold_reader(false);
    });
    sink->present(frame.view());
    std::string sent = p.take();
    release.join();
    decoded_screen screen(23, 9);
    screen.feed(sent);
    expect_shows(screen, frame, same);
    EXPECT_EQ(screen.glyphs, 23 * 9);
}

TEST(OutputTerm, Palette256UsesNearestXtermColours)
{
    pty_pair p(16, 6);
    ASSERT_TRUE(p.ok);
    p.start_reading();
    auto sink = open_on(p, term::color_mode::palette256);
    ASSERT_NE(sink, nullptr);
    render::canvas frame = random_frame(16, 12, 3);
    sink->present(frame.view());
    decoded_screen screen(16, 6);
    screen.palette = term::palette_rgb;
    screen.feed(p.take());
    expect_shows(screen, frame, via_palette);
}

TEST(OutputTerm, PaletteIndexIsNearest)
{
    // Exhaustive over a coarse grid: no palette entry (16..255) is closer.
    for (std::uint32_t r = 0; r < 256; r += 17)
        for (std::uint32_t g = 0; g < 256; g += 17)
            for (std::uint32_t b = 0; b < 256; b += 17) {
                std::uint32_t c = r << 16 | g << 8 | b;
                auto d2 = [c](std::uint32_t q) {
                    int dr = int(c >> 16) - int(q >> 16), dg = int(c >> 8 & 255) - int(q >> 8 & 255),
                        db = int(c & 255) - int(q & 255);
                    return dr * dr + dg * dg + db * db;
                };
                int best = d2(term::palette_rgb(term::palette_index(c)));
                for (int i = 16; i < 256; ++i)
                    ASSERT_LE(best, d2(term::palette_rgb(static_cast<std::uint8_t>(i))) + 0) << std::hex << c;
            }
}

TEST(OutputTerm, FollowsResize)
{
    pty_pair p(20, 8);
    ASSERT_TRUE(p.ok);
    p.start_reading();
    auto sink = open_on(p, term::color_mode::truecolor);
    ASSERT_NE(sink, nullptr);
    EXPECT_EQ(sink->mode().width, 20);
    p.resize(31, 5);
    raise(SIGWINCH);  // the kernel signals only the pty's own foreground group
    host::video_mode m = sink->mode();
    EXPECT_EQ(m.width, 31);
    EXPECT_EQ(m.height, 10);
    p.take();
    render::canvas frame = random_frame(31, 10, 11);
    sink->present(frame.view());
    decoded_screen screen(31, 5);
    screen.feed(p.take());
    expect_shows(screen, frame, same);  // every cell redrawn after the resize
}

TEST(OutputTerm, CloseRestoresTermiosAndScreen)
{
    pty_pair p(10, 4);
    ASSERT_TRUE(p.ok);
    termios before{};
    ASSERT_EQ(tcgetattr(p.slave, &before), 0);
    p.start_reading();
    auto sink = open_on(p, term::color_mode::truecolor);
    ASSERT_NE(sink, nullptr);
    termios during{};
    tcgetattr(p.slave, &during);
    EXPECT_EQ(during.c_lflag & (ICANON | ECHO | ISIG), 0u);
    std::string opened = p.take();
    EXPECT_NE(opened.find("\x1b[?1049h"), std::string::npos);
    EXPECT_NE(opened.find("\x1b[?25l"), std::string::npos);
    sink.reset();
    termios after{};
    tcgetattr(p.slave, &after);
    EXPECT_EQ(after.c_lflag, before.c_lflag);
    EXPECT_EQ(after.c_iflag, before.c_iflag);
    std::string closed = p.take();
    EXPECT_NE(closed.find("\x1b[?25h"), std::string::npos);
    EXPECT_NE(closed.find("\x1b[?1049l"), std::string::npos);
}

// Reads `want` keyboard bytes through the sink, waiting for them to cross
// the pty (10 s at most, for a broken test) instead of guessing a delay.
std::size_t read_keys(platform::term_sink& sink, const pty_pair& p, std::uint8_t* bytes, std::size_t want)
{
    std::size_t got = 0;
    for (int i = 0; i < 100 && got < want; ++i) {
        pollfd ready{p.slave, POLLIN, 0};
        if (poll(&ready, 1, 100) > 0)
            got += sink.read_keyboard(bytes + got, want - got);
    }
    return got;
}

// The sink hands the raw bytes to the input layer's terminal decoder.
TEST(OutputTerm, KeysFromThePtyReachTheInputDecoder)
{
    pty_pair p(10, 4);
    ASSERT_TRUE(p.ok);
    auto sink = open_on(p, term::color_mode::truecolor);
    ASSERT_NE(sink, nullptr);
    ASSERT_EQ(write(p.master, "\x1b[A ", 4), 4);
    input::term_decoder d;
    std::uint8_t bytes[64];
    std::size_t n = read_keys(*sink, p, bytes, 4);
    d.feed({bytes, n}, 1'000'000'000);
    auto held = d.held(1'000'000'000);
    EXPECT_TRUE(held[input::ev::key_up]);
    EXPECT_TRUE(held[input::ev::key_space]);
    EXPECT_FALSE(held[input::ev::key_left]);
    ASSERT_EQ(write(p.master, "\x03", 1), 1);  // Ctrl-C is a key in raw mode, not SIGINT
    n = read_keys(*sink, p, bytes, 1);
    d.feed({bytes, n}, 1'010'000'000);
    EXPECT_TRUE(d.interrupted());
}

}  // namespace

namespace {

// The sink asks for the kitty keyboard protocol and focus reports, and
// takes both back on close; with kitty_keys off (--legacy-keys) it asks for
// neither. Keys a kitty terminal sends (its answer, a press, a release) reach
// the decoder as a held key and its release.
TEST(OutputTerm, AsksForTheKittyKeyboardProtocolAndPopsItOnClose)
{
    const std::string push = "\x1b[>11u\x1b[?u\x1b[?1004h", pop = "\x1b[?1004l\x1b[<u";
    {
        pty_pair p(10, 4);
        ASSERT_TRUE(p.ok);
        p.start_reading();
        auto sink = open_on(p, term::color_mode::truecolor);
        ASSERT_NE(sink, nullptr);
        EXPECT_NE(p.take().find(push), std::string::npos);
        ASSERT_EQ(write(p.master, "\x1b[?11u\x1b[119u", 12), 12);
        input::term_decoder d;
        std::uint8_t bytes[64];
        d.feed({bytes, read_keys(*sink, p, bytes, 12)}, 0);
        EXPECT_TRUE(d.reports_releases());
        EXPECT_TRUE(d.held(10'000'000'000)[input::key_of_name("w")]);  // no repeat needed
        ASSERT_EQ(write(p.master, "\x1b[119;1:3u", 10), 10);
        d.feed({bytes, read_keys(*sink, p, bytes, 10)}, 10'000'000'000);
        EXPECT_FALSE(d.held(10'000'000'000)[input::key_of_name("w")]);
        sink.reset();
        EXPECT_NE(p.take().find(pop), std::string::npos);
    }
    pty_pair p(10, 4);
    ASSERT_TRUE(p.ok);
    p.start_reading();
    platform::term_options o;
    o.out_fd = o.in_fd = p.slave;
    o.kitty_keys = false;
    std::string error;
    auto sink = platform::open_term(o, error);
    ASSERT_NE(sink, nullptr) << error;
    std::string opened = p.take();
    sink.reset();
    std::string closed = p.take();
    EXPECT_EQ(opened.find("\x1b[>"), std::string::npos);
    EXPECT_EQ(closed.find("\x1b[<u"), std::string::npos);
    EXPECT_NE(closed.find("\x1b[?1049l"), std::string::npos);
}

}  // namespace
