// The default buffer memory (operator new) and the installed one.
#include "render/memory.h"

namespace render {

namespace {

void* allocate_new(std::size_t bytes) { return ::operator new(bytes); }
void release_new(void* block, std::size_t) { ::operator delete(block); }

buffer_memory installed{allocate_new, release_new};

}  // namespace

void use_buffer_memory(buffer_memory memory) { installed = memory; }

const buffer_memory& current_buffer_memory() { return installed; }

}  // namespace render
