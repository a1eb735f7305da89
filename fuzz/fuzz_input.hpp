#pragma once
// Helpers shared by the libFuzzer targets: the input as a file for readers that take a path,
// and a stop for invariants that must hold (libFuzzer reports the abort as a crash).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace vgyro::fuzz {

// A file of this process's own, rewritten with each input and removed at exit: in /dev/shm
// (memory) where there is one, since truncating a file on a disk file system takes
// milliseconds.
class InputFile {
public:
    explicit InputFile(const char* extension)
        : path_(std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                "/vgyro-fuzz-" + std::to_string(::getpid()) + extension) {}
    ~InputFile() { std::remove(path_.c_str()); }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    const std::string& write(const std::uint8_t* data, std::size_t size) const {
        std::ofstream(path_, std::ios::binary | std::ios::trunc)
            .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return path_;
    }

private:
    std::string path_;
};

[[noreturn]] inline void invariantFailed(const char* what) {
    std::fprintf(stderr, "invariant failed: %s\n", what);
    std::abort();
}

} // namespace vgyro::fuzz
