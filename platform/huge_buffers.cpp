// Huge-page buffers through mmap and madvise(MADV_HUGEPAGE). The kernel's
// transparent huge pages are often in "madvise" mode, where only advised
// regions get them. Where they are off the advice is ignored and the block
// is an ordinary mapping (still no worse than malloc's own mmap).
#include "huge_buffers.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

#include "render/memory.h"

namespace platform {

namespace {

constexpr std::size_t huge_page = std::size_t{2} << 20;
constexpr std::size_t large_block = std::size_t{1} << 20;

std::size_t mapped_size(std::size_t bytes) { return (bytes + huge_page - 1) / huge_page * huge_page; }

// Maps one huge page more than needed and unmaps the unaligned head and
// the tail, leaving exactly mapped_size(bytes) at a 2 MiB boundary.
void* allocate(std::size_t bytes)
{
    if (bytes < large_block) return ::operator new(bytes);
    const std::size_t size = mapped_size(bytes);
    void* raw = mmap(nullptr, size + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + huge_page - 1) & ~(huge_page - 1);
    if (aligned > start) munmap(raw, aligned - start);
    const std::uintptr_t end = start + size + huge_page;
    if (end > aligned + size) munmap(reinterpret_cast<void*>(aligned + size), end - (aligned + size));
    void* block = reinterpret_cast<void*>(aligned);
    madvise(block, size, MADV_HUGEPAGE);
    return block;
}

void release(void* block, std::size_t bytes)
{
    if (bytes < large_block) ::operator delete(block);
    else munmap(block, mapped_size(bytes));
}

}  // namespace

void use_huge_page_buffers() { render::use_buffer_memory({allocate, release}); }

}  // namespace platform
