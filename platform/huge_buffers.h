// Large drawing buffers in transparent huge pages (see render/memory.h).
#pragma once

namespace platform {

// Installs the allocator: blocks of 1 MiB and more are mapped 2 MiB-aligned
// and advised as huge pages, so that a 1280x720 canvas costs two page
// faults instead of about 900; smaller blocks come from operator new. Call
// once at the start of main, before the first canvas.
void use_huge_page_buffers();

}  // namespace platform
