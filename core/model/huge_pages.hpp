#pragma once
// Full-length series (an overnight recording is gigabytes) backed by transparent huge pages
// where the kernel gives them on request (Linux THP in "madvise" mode, Debian's default): a
// 2 MiB run then costs one page fault and one TLB entry instead of 512 of each. On this
// project's 2-core VM, where a page fault costs microseconds, that took the 12 h GUI open from
// 9.4 to 7.1 s of CPU. Only how the kernel backs the memory changes, never a value.

#include <Eigen/Core>
#include <cstddef>

namespace vgyro {

// Asks for huge pages on the whole 2 MiB-aligned runs inside [data, data + bytes): nothing
// for shorter buffers, or where the kernel has none. Call it before the memory is written.
void adviseHugePages(void* data, std::size_t bytes);

template <typename Derived> void adviseHugePages(Eigen::PlainObjectBase<Derived>& storage) {
    adviseHugePages(storage.data(),
                    static_cast<std::size_t>(storage.size()) * sizeof(typename Derived::Scalar));
}

// Uninitialised storage of the given size, advised as above.
Eigen::VectorXd hugePagedVector(Eigen::Index size);
Eigen::VectorXf hugePagedFloatVector(Eigen::Index size);

} // namespace vgyro
