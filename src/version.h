// The program's name and version, shown by --version and stored in replays.
#pragma once

namespace rh {
inline constexpr const char* program_name = "Relative Hell for framebuffers";
inline constexpr const char* version = "0.1.0";
}  // namespace rh
