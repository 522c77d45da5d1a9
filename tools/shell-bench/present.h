// The cost of presenting a frame, with and without the fused clear (present.cpp).
#pragma once

namespace shell_bench {

// Prints the per-frame CPU time of presenting a w x h frame through the
// framebuffer sink, clear separate against fused, and of a whole title frame.
void present_cost(int w, int h);

}  // namespace shell_bench
