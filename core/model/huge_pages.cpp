#include "core/model/huge_pages.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vgyro {

void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHugePageBytes = std::uintptr_t{2} << 20U;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
    const std::uintptr_t end = (begin + bytes) & ~(kHugePageBytes - 1);
    if (data != nullptr && first < end) {
        // Advice only: a kernel without THP refuses it (EINVAL) and the memory stays as it is.
        ::madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
    }
#else
    static_cast<void>(data);
    static_cast<void>(bytes);
#endif
}

Eigen::VectorXd hugePagedVector(Eigen::Index size) {
    Eigen::VectorXd storage(size);
    adviseHugePages(storage);
    return storage;
}

Eigen::VectorXf hugePagedFloatVector(Eigen::Index size) {
    Eigen::VectorXf storage(size);
    adviseHugePages(storage);
    return storage;
}

} // namespace vgyro
