#pragma once
// A pseudo-terminal pair for serial tests and benchmarks: the program under test opens the
// slave side by its path like any serial port; the test writes the "device" bytes into
// the master side and closes it to simulate an unplug.

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <span>
#include <stdexcept>
#include <string>
#include <termios.h>
#include <unistd.h>

namespace vgyro::test {

class PtyPair {
public:
    PtyPair() {
        std::array<char, 256> name{};
        int slave = -1;
        if (::openpty(&master_, &slave, name.data(), nullptr, nullptr) != 0) {
            throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
        }
        // Raw from the start, so bytes written before the port is configured are not
        // echoed or translated; the port under test opens its own descriptor.
        termios mode{};
        ::tcgetattr(slave, &mode);
        ::cfmakeraw(&mode);
        ::tcsetattr(slave, TCSANOW, &mode);
        ::close(slave);
        // A program the test starts must not hold the master open: closing it is the unplug.
        ::fcntl(master_, F_SETFD, FD_CLOEXEC);
        slavePath_ = name.data();
    }
    ~PtyPair() { closeMaster(); }
    PtyPair(const PtyPair&) = delete;
    PtyPair& operator=(const PtyPair&) = delete;

    const std::string& slavePath() const { return slavePath_; }

    // Writes every byte (blocking while the reader is behind). False once closed.
    bool write(std::span<const std::uint8_t> bytes) const {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t count = ::write(master_, bytes.data() + done, bytes.size() - done);
            if (count < 0) {
                if (errno == EINTR) {
                    continue;
                }
                return false;
            }
            done += static_cast<std::size_t>(count);
        }
        return true;
    }

    // The "unplug": the slave side sees a hang-up.
    void closeMaster() {
        if (master_ >= 0) {
            ::close(master_);
            master_ = -1;
        }
    }

private:
    int master_ = -1;
    std::string slavePath_;
};

} // namespace vgyro::test
