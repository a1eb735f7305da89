#include "core/pipeline/background_priority.hpp"

#ifdef __linux__
#include <cerrno>
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace vgyro {

namespace {
constexpr int kNiceIncrement = 5; // about a third of the GUI thread's weight
} // namespace

void runBehindTheGuiThread() {
#ifdef __linux__
    // On Linux the nice value belongs to the thread (its tid), not to the whole process.
    const auto tid = static_cast<id_t>(::gettid());
    errno = 0;
    const int current = ::getpriority(PRIO_PROCESS, tid);
    if (errno == 0) {
        ::setpriority(PRIO_PROCESS, tid, current + kNiceIncrement); // best effort
    }
#endif
}

} // namespace vgyro
