// Writes the fuzz seed corpora (fixedpoint-tests/corpus/<parser>/) from the
// test vectors, so the seeds and the tests' data cannot drift apart.
//   build/input-seeds [DIR]     (default fixedpoint-tests/corpus)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "input_vectors.h"

namespace iv = input_vectors;

namespace {

bool write(const std::filesystem::path& dir, const char* parser, const char* name, const iv::bytes& data)
{
    std::filesystem::create_directories(dir / parser);
    std::ofstream out(dir / parser / name, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
    if (!out) std::fprintf(stderr, "input-seeds: cannot write %s/%s/%s\n", dir.c_str(), parser, name);
    return static_cast<bool>(out);
}

iv::bytes text(std::string_view s) { return iv::bytes(s.begin(), s.end()); }

iv::bytes tagged(std::uint8_t tag, const iv::bytes& b)
{
    iv::bytes out{tag};
    out.insert(out.end(), b.begin(), b.end());
    return out;
}

// [len lo, len hi] descriptor, then reports.
iv::bytes with_descriptor(const iv::bytes& d, std::initializer_list<iv::bytes> reports)
{
    iv::bytes out{static_cast<std::uint8_t>(d.size()), static_cast<std::uint8_t>(d.size() >> 8)};
    out.insert(out.end(), d.begin(), d.end());
    for (const iv::bytes& r : reports) out.insert(out.end(), r.begin(), r.end());
    return out;
}

}  // namespace

int main(int argc, char** argv)
{
    std::filesystem::path dir = argc > 1 ? argv[1] : "fixedpoint-tests/corpus";
    bool ok = true;
    ok &= write(dir, "hid_descriptor", "dualshock4", iv::ds4_descriptor);
    ok &= write(dir, "hid_descriptor", "dualsense", iv::dualsense_descriptor);
    ok &= write(dir, "hid_descriptor", "switch_pro", iv::switch_pro_descriptor);
    ok &= write(dir, "hid_descriptor", "generic", iv::generic_descriptor);
    ok &= write(dir, "hid_report", "dualshock4_cross", tagged(0, iv::ds4({{5, 0x28}})));
    ok &= write(dir, "hid_report", "dualsense_hat", tagged(1, iv::dualsense({{8, 0x07}})));
    ok &= write(dir, "hid_report", "switch_pro_stick", tagged(2, iv::switch_pro({{6, 0x40}, {7, 0x0e}})));
    ok &= write(dir, "hid_report", "switch_pro_reply", tagged(2, iv::report(64, 0, {{0, 0x81}})));
    ok &= write(dir, "hid_report", "xbox360_a", tagged(3, iv::xbox360({{3, 0x10}})));
    ok &= write(dir, "hid_generic", "generic_two_reports",
                with_descriptor(iv::generic_descriptor, {iv::generic({}), iv::generic({{5, 0x01}})}));
    ok &= write(dir, "hid_generic", "dualshock4", with_descriptor(iv::ds4_descriptor, {iv::ds4({{5, 0x23}})}));
    ok &= write(dir, "hid_generic", "switch_pro", with_descriptor(iv::switch_pro_descriptor, {iv::switch_pro({})}));
    ok &= write(dir, "evdev_stream", "ds4_time64", tagged(0, iv::encode_events(iv::ds4_evdev_stream, 24)));
    ok &= write(dir, "evdev_stream", "ds4_time32", tagged(1, iv::encode_events(iv::ds4_evdev_stream, 16)));
    ok &= write(dir, "evdev_stream", "keyboard_time64", tagged(0, iv::encode_events(iv::keyboard_stream, 24)));
    // A keyboard's capabilities (keys 1..111) carried in the input, then its stream.
    iv::bytes caps(1 + 96 + 8 + 64, 0);
    caps[0] = 2;
    for (int k = 1; k <= 111; ++k) caps[1 + k / 8] |= static_cast<std::uint8_t>(1u << (k % 8));
    iv::bytes keyboard = iv::encode_events(iv::keyboard_stream, 24);
    caps.insert(caps.end(), keyboard.begin(), keyboard.end());
    ok &= write(dir, "evdev_stream", "keyboard_own_caps", caps);
    ok &= write(dir, "gamecontrollerdb", "sample", text(iv::db_sample));
    ok &= write(dir, "gamecontrollerdb", "one_line",
                text("030000005e0400008e02000000000000,X360 Controller,a:b0,b:b1,x:b2,y:b3,leftx:a0,lefty:a1,"
                     "-rightx:a3,+rightx:a3~,dpup:h0.1,platform:Linux,\n"));
    ok &= write(dir, "config_ini", "sample", text(iv::config_sample));
    ok &= write(dir, "config_ini", "keys_only", text("[keys]\nfire = space\nquit = f10, esc\n"));
    ok &= write(dir, "debounce", "bouncing_press", iv::bytes{0, 1, 2, 0, 2, 1, 3, 0, 1, 1, 200, 0, 2, 1, 2, 0});
    ok &= write(dir, "debounce", "slow_taps", iv::bytes{10, 1, 100, 0, 100, 1, 100, 0});
    ok &= write(dir, "term_keys", "arrows_and_space", text("\x1b[A\x1b[A \x1bOD\xff\x1b[21~q"));
    ok &= write(dir, "term_keys", "split_sequence", text("w\x1b[\xff" "1;5C\r\x1b"));
    return ok ? 0 : 1;
}
