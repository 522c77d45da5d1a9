// libFuzzer target for the replay decoder: any input must either decode
// into a replay that re-encodes to the same bytes, or give an error that
// names the file and a position inside it. Each input is tried as it is and
// with its last four bytes replaced by the right CRC-32, so the fuzzer also
// reaches the structural checks behind the checksum. Run: make fuzz-shell.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "shell/bytes.h"
#include "shell/replay.h"

namespace {

void check(std::string_view bytes)
{
    std::size_t size = bytes.size();
    shell::decoded_replay d = shell::decode_replay(bytes, "fuzz.rhr");
    if (d.value) {
        if (shell::encode_replay(*d.value) != bytes) std::abort();
        shell::replay_player player(*d.value);
        while (!player.done()) player.next();
    } else if (d.error.rfind("fuzz.rhr: byte ", 0) != 0 || std::stoul(d.error.substr(15)) > size) {
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::string bytes(reinterpret_cast<const char*>(data), size);
    check(bytes);
    if (size >= 4) {
        std::uint32_t crc = shell::crc32(std::string_view(bytes).substr(0, size - 4));
        for (int i = 0; i < 4; ++i) bytes[size - 4 + i] = static_cast<char>(crc >> (8 * i));
        check(bytes);
    }
    return 0;
}
