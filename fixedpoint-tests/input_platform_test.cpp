// The platform input code against stand-ins: a pipe carrying a recorded
// evdev stream, a fake sysfs tree holding a report descriptor, and the real
// hidapi, libusb and libgpiod on a machine with no such devices.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "input_backends.h"
#include "input.h"
#include "input_vectors.h"

namespace iv = input_vectors;

namespace {

// struct input_event of this process: two longs of time, then 8 bytes.
constexpr int host_record = static_cast<int>(2 * sizeof(long) + 8);

std::filesystem::path temp_dir(const char* name)
{
    std::filesystem::path p = std::filesystem::temp_directory_path() / ("relhell-input-" + std::to_string(getpid()) + name);
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

std::string captured(const std::function<void(std::FILE*)>& write)
{
    std::FILE* f = std::tmpfile();
    write(f);
    std::fflush(f);
    std::rewind(f);
    std::string s;
    for (int ch; (ch = std::fgetc(f)) != EOF;) s += static_cast<char>(ch);
    std::fclose(f);
    return s;
}

}  // namespace

TEST(InputPlatform, EvdevDrainReadsARecordedStreamFromAPipe)
{
    input::evdev_caps caps;
    for (int k = 0x130; k <= 0x13e; ++k) caps.keys[k] = true;
    for (int a : {0, 1, 2, 3, 4, 5, 0x10, 0x11}) {
        caps.abs[a] = true;
        caps.ranges[a] = a >= 0x10 ? input::axis_range{-1, 1, 0, 0} : input::axis_range{0, 255, 0, 0};
    }
    input::evdev_decoder d(caps);
    iv::bytes stream = iv::encode_events(iv::ds4_evdev_stream, host_record);
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    // First two frames, split mid-record so the decoder must carry a tail.
    std::size_t first = 7 * host_record + 5;
    ASSERT_EQ(write(fds[1], stream.data(), first), static_cast<ssize_t>(first));
    std::vector<std::uint8_t> pending;
    close(fds[1]);
    EXPECT_FALSE(platform::evdev_drain(fds[0], d, pending, nullptr));  // the pipe ended
    close(fds[0]);
    EXPECT_EQ(pending.size(), 5u);
    EXPECT_EQ(d.frames(), 2u);
    EXPECT_TRUE(d.joystick().button(0));  // cross, from frame 2
    EXPECT_EQ(d.joystick().axes[0], 32767);
}

// A pad's press and release that both arrive between two ticks (two SYN
// frames) still give the action for one tick, as a keyboard tap does: the
// cross button (fire) and a d-pad tap (thrust_up), then nothing.
TEST(InputPlatform, EvdevPadTapWithinOneTickIsSeenForOneTick)
{
    input::evdev_caps caps;
    for (int k = 0x130; k <= 0x13e; ++k) caps.keys[k] = true;
    for (int a : {0, 1, 0x10, 0x11}) {
        caps.abs[a] = true;
        caps.ranges[a] = a >= 0x10 ? input::axis_range{-1, 1, 0, 0} : input::axis_range{0, 255, 0, 0};
    }
    input::evdev_decoder d(caps);
    input::joystick_numbering numbering(caps);
    input::pad_mapping mapping = input::mapping_from_kernel_codes(numbering.button_of_key, input::ev::key_count,
                                                                  numbering.axis_of_abs, input::ev::abs_count, numbering.hats);
    input::hub hub(input::default_config().map);
    hub.pad_added(7, "stand-in pad");
    const std::vector<iv::event> taps = {
        {2, 0, 3, 0x00, 128}, {2, 0, 3, 0x01, 128}, {2, 0, 0, 0, 0},
        {2, 1000, 1, 0x130, 1}, {2, 1000, 0, 0, 0}, {2, 3000, 1, 0x130, 0}, {2, 3000, 0, 0, 0},
        {2, 4000, 3, 0x11, -1}, {2, 4000, 0, 0, 0}, {2, 6000, 3, 0x11, 0}, {2, 6000, 0, 0, 0},
    };
    iv::bytes stream = iv::encode_events(taps, host_record);
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    ASSERT_EQ(write(fds[1], stream.data(), stream.size()), static_cast<ssize_t>(stream.size()));
    close(fds[1]);
    std::vector<std::uint8_t> pending;
    EXPECT_FALSE(platform::evdev_read_pad(fds[0], d, pending, mapping, 7, hub, nullptr));  // the pipe ended
    close(fds[0]);
    EXPECT_FALSE(d.joystick().button(0));  // released again before the tick
    input::tick_command tick = hub.take().player[0];
    EXPECT_TRUE(tick.held(input::action::fire));
    EXPECT_TRUE(tick.held(input::action::thrust_up));
    input::tick_command next = hub.take().player[0];
    EXPECT_FALSE(next.held(input::action::fire));
    EXPECT_FALSE(next.held(input::action::thrust_up));
}

TEST(InputPlatform, HidrawDescriptorComesFromSysfs)
{
    std::filesystem::path root = temp_dir("-sysfs");
    std::filesystem::create_directories(root / "sys/class/hidraw/hidraw3/device");
    {
        std::ofstream out(root / "sys/class/hidraw/hidraw3/device/report_descriptor", std::ios::binary);
        out.write(reinterpret_cast<const char*>(iv::ds4_descriptor.data()), static_cast<std::streamsize>(iv::ds4_descriptor.size()));
    }
    std::vector<std::uint8_t> got;
    EXPECT_TRUE(platform::read_hidraw_descriptor(root.string() + "/", "/dev/hidraw3", got));
    EXPECT_EQ(got, iv::ds4_descriptor);
    EXPECT_FALSE(platform::read_hidraw_descriptor(root.string() + "/", "/dev/hidraw4", got));
    EXPECT_FALSE(platform::read_hidraw_descriptor(root.string() + "/", "1-2:1.0", got));
    std::filesystem::remove_all(root);
}

TEST(InputPlatform, ListInputsNamesEverySourceAndThePinMap)
{
    std::filesystem::path dir = temp_dir("-config");
    {
        std::ofstream ini(dir / "relhell.conf");
        ini << "[gpio]\nchip = gpiochip0\nfire = 17\ncoin = label:COIN1\n[keys]\nfire = j\n";
        std::ofstream db(dir / "gamecontrollerdb.txt");
        db << iv::db_sample;
    }
    platform::input_options options;
    options.config_dir = dir.string();
    std::string text = captured([&](std::FILE* f) { EXPECT_EQ(platform::list_inputs(f, options), 0); });
    EXPECT_NE(text.find("GameControllerDB: 9 mappings"), std::string::npos) << text;
    EXPECT_NE(text.find("evdev (/dev/input/event*):"), std::string::npos) << text;
    EXPECT_NE(text.find("hidapi (HID gamepads):"), std::string::npos) << text;
    EXPECT_NE(text.find("libusb (Xbox 360 wired protocol):"), std::string::npos) << text;
    EXPECT_NE(text.find("libgpiod (GPIO chips):"), std::string::npos) << text;
    EXPECT_NE(text.find("pin map on gpiochip0, debounce 5 ms, active-low, bias pull-up:"), std::string::npos) << text;
    EXPECT_NE(text.find("line 17 -> "), std::string::npos) << text;
    EXPECT_NE(text.find(": fire, menu_ok\n"), std::string::npos) << text;  // fire is also ok on an arcade panel
    EXPECT_NE(text.find("label COIN1"), std::string::npos) << text;
    EXPECT_NE(text.find(" j=fire"), std::string::npos) << text;
    EXPECT_EQ(text.find(" space=fire"), std::string::npos) << text;
    std::filesystem::remove_all(dir);
}

TEST(InputPlatform, OpenPollCloseWithoutGrabbing)
{
    // No grab and no HID: on a desktop with devices this must not take the
    // keyboard away from whoever runs the tests.
    std::filesystem::path dir = temp_dir("-nograb");
    {
        std::ofstream ini(dir / "relhell.conf");
        ini << "[input]\ngrab = no\nhid = off\n";
    }
    platform::input_options options;
    options.config_dir = dir.string();
    std::string log = captured([&](std::FILE* f) {
        ASSERT_TRUE(platform::input_open(options, f));
        input::tick_input in = platform::input_poll(0);
        EXPECT_FALSE(in.hold);
        EXPECT_EQ(in.player[0].buttons, 0u);
        const std::uint8_t space_then_up[] = {' ', 0x1b, '[', 'A'};
        platform::input_terminal_bytes(space_then_up, sizeof space_then_up, 1'000'000);
        in = platform::input_poll(2'000'000);
        EXPECT_EQ(in.player[0].buttons, input::bit(input::action::fire) | input::bit(input::action::thrust_up) |
                                            input::bit(input::action::menu_up));
        in = platform::input_poll(900'000'000);  // no repeats came: released
        EXPECT_EQ(in.player[0].buttons, 0u);
        platform::input_close();
    });
    EXPECT_EQ(log.find("cannot read"), std::string::npos) << log;
    std::filesystem::remove_all(dir);
}
