// The canvas and the rasterizer take their large buffers from the installed
// buffer memory, and the huge-page allocator gives usable, aligned blocks.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "../platform/huge_buffers.h"
#include "render/canvas.h"
#include "render/memory.h"
#include "render/painter.h"

namespace {

std::size_t allocated_bytes = 0, released_bytes = 0;

void* counting_allocate(std::size_t bytes)
{
    allocated_bytes += bytes;
    return ::operator new(bytes);
}

void counting_release(void* block, std::size_t bytes)
{
    released_bytes += bytes;
    ::operator delete(block);
}

TEST(RenderMemory, CanvasAndCoverageBufferUseTheInstalledMemory)
{
    const render::buffer_memory before = render::current_buffer_memory();
    allocated_bytes = released_bytes = 0;
    render::use_buffer_memory({counting_allocate, counting_release});
    {
        render::canvas c(64, 32);
        EXPECT_EQ(allocated_bytes, 64u * 32u * 4u);
        render::painter p(c.view());
        // A zigzag (y turns four times) takes the dense accumulation; a
        // convex shape would be walked a row at a time without it.
        const render::point zigzag[] = {render::pt(4, 4), render::pt(20, 12), render::pt(36, 4), render::pt(52, 12), render::pt(28, 28)};
        p.fill_polygon(zigzag, render::colour{0xffffff});
        EXPECT_GT(allocated_bytes, 64u * 32u * 4u);  // the dense coverage buffer
        EXPECT_EQ(c.row(16)[28], 0xffffffu);
    }
    EXPECT_EQ(released_bytes, allocated_bytes);
    render::use_buffer_memory(before);
}

TEST(RenderMemory, HugePageBuffersAreAlignedAndUsable)
{
    const render::buffer_memory before = render::current_buffer_memory();
    platform::use_huge_page_buffers();
    for (std::size_t bytes : {std::size_t{100}, std::size_t{1} << 20, std::size_t{3686400}, std::size_t{5} << 20}) {
        void* block = render::current_buffer_memory().allocate(bytes);
        ASSERT_NE(block, nullptr);
        if (bytes >= std::size_t{1} << 20) {
            EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block) % (std::size_t{2} << 20), 0u) << bytes;
        }
        std::memset(block, 0x5a, bytes);
        EXPECT_EQ(static_cast<unsigned char*>(block)[bytes - 1], 0x5a);
        render::current_buffer_memory().release(block, bytes);
    }
    {
        render::canvas c(1280, 720);
        EXPECT_EQ(c.row(719)[1279], 0u);  // a canvas starts black
        c.row(719)[1279] = 7;
        render::canvas copy = c;
        EXPECT_EQ(copy.row(719)[1279], 7u);
    }
    render::use_buffer_memory(before);
}

}  // namespace
