// Where the large buffers of drawing come from: the canvas and the
// rasterizer's dense coverage buffer (megabytes at full-HD sizes).
//
// Fresh memory is paid for page by page when it is first touched (a fault
// and a zeroed page each), which for a 1280x720 canvas costs more than
// drawing the first frame. The platform may install an allocator that hands
// out large blocks in huge pages; the default is operator new. Install it
// once, before the first canvas exists: blocks are released by the
// allocator that is installed when they are freed.
#pragma once

#include <cstddef>
#include <new>

namespace render {

struct buffer_memory {
    void* (*allocate)(std::size_t bytes);  // never nullptr: throws std::bad_alloc instead
    void (*release)(void* block, std::size_t bytes);
};

void use_buffer_memory(buffer_memory memory);
const buffer_memory& current_buffer_memory();

// A std::allocator for the buffers above, through current_buffer_memory().
template <class T>
struct buffer_allocator {
    using value_type = T;
    buffer_allocator() = default;
    template <class U>
    buffer_allocator(const buffer_allocator<U>&)
    {
    }
    T* allocate(std::size_t n) { return static_cast<T*>(current_buffer_memory().allocate(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) { current_buffer_memory().release(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const buffer_allocator<U>&) const
    {
        return true;
    }
};

}  // namespace render
