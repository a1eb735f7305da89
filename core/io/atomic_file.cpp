#include "core/io/atomic_file.hpp"

#include <cerrno>
#include <fcntl.h>
#include <random>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace vgyro {
namespace {

constexpr std::size_t kStreamBufferBytes = 64 * 1024;

[[noreturn]] void throwSystemError(int errorNumber, const std::string& what) {
    throw std::system_error(errorNumber, std::generic_category(), what);
}

// Like mkstemp, but with mode 0666 so the umask applies and the renamed file gets the
// same permissions a plain open() would have given it (mkstemp forces 0600).
int createTemporaryFile(const std::string& targetPath, std::string& temporaryPath) {
    static constexpr std::string_view kAlphabet =
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    thread_local std::mt19937_64 random{std::random_device{}()};
    std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
    constexpr int kAttempts = 100;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        std::string candidate = targetPath + ".tmp.";
        for (int i = 0; i < 6; ++i) {
            candidate += kAlphabet[pick(random)];
        }
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            temporaryPath = std::move(candidate);
            return fd;
        }
        if (errno != EEXIST) {
            throwSystemError(errno, "cannot create a temporary file for '" + targetPath + "'");
        }
    }
    throwSystemError(EEXIST, "cannot create a temporary file for '" + targetPath + "'");
}

std::string directoryOf(const std::string& path) {
    const auto slash = path.rfind('/');
    if (slash == std::string::npos) {
        return ".";
    }
    return slash == 0 ? "/" : path.substr(0, slash);
}

// Makes the rename itself durable. File systems that cannot sync a directory say EINVAL;
// there is nothing more to do on those.
void syncDirectory(const std::string& directory) {
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        throwSystemError(errno, "cannot open directory '" + directory + "' to sync it");
    }
    const int syncResult = ::fsync(fd);
    const int syncError = errno;
    ::close(fd);
    if (syncResult != 0 && syncError != EINVAL) {
        throwSystemError(syncError, "cannot sync directory '" + directory + "'");
    }
}

} // namespace

FdStreamBuf::FdStreamBuf(int fd)
    : fd_(fd)
    , buffer_(kStreamBufferBytes) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
}

FdStreamBuf::int_type FdStreamBuf::overflow(int_type ch) {
    if (!flushBuffer()) {
        return traits_type::eof();
    }
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(ch);
        pbump(1);
    }
    return traits_type::not_eof(ch);
}

std::streamsize FdStreamBuf::xsputn(const char* data, std::streamsize count) {
    const auto bytes = static_cast<std::size_t>(count);
    const auto room = static_cast<std::size_t>(epptr() - pptr());
    if (bytes <= room) {
        traits_type::copy(pptr(), data, bytes);
        pbump(static_cast<int>(count));
        return count;
    }
    // Large blocks bypass the buffer instead of being copied through it.
    if (!flushBuffer() || !writeAll(data, bytes)) {
        return 0;
    }
    return count;
}

int FdStreamBuf::sync() {
    return flushBuffer() ? 0 : -1;
}

bool FdStreamBuf::flushBuffer() {
    const auto pending = static_cast<std::size_t>(pptr() - pbase());
    const bool written = writeAll(pbase(), pending);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return written;
}

bool FdStreamBuf::writeAll(const char* data, std::size_t count) {
    if (writeError_ != 0) {
        return false;
    }
    while (count > 0) {
        const ssize_t written = ::write(fd_, data, count);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            writeError_ = errno;
            return false;
        }
        data += written;
        count -= static_cast<std::size_t>(written);
    }
    return true;
}

AtomicFileWriter::AtomicFileWriter(std::string targetPath)
    : targetPath_(std::move(targetPath))
    , fd_(createTemporaryFile(targetPath_, temporaryPath_))
    , buffer_(fd_)
    , stream_(&buffer_) {}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
    if (!committed_) {
        ::unlink(temporaryPath_.c_str());
    }
}

void AtomicFileWriter::commit() {
    if (committed_) {
        throw std::logic_error("'" + targetPath_ + "' was already committed");
    }
    stream_.flush();
    if (buffer_.writeError() != 0) {
        throwSystemError(buffer_.writeError(), "cannot write '" + temporaryPath_ + "'");
    }
    if (!stream_) {
        throw std::runtime_error("cannot write '" + temporaryPath_ + "': stream failed");
    }
    if (::fsync(fd_) != 0) {
        throwSystemError(errno, "cannot sync '" + temporaryPath_ + "'");
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        throwSystemError(errno, "cannot close '" + temporaryPath_ + "'");
    }
    if (::rename(temporaryPath_.c_str(), targetPath_.c_str()) != 0) {
        throwSystemError(errno, "cannot rename '" + temporaryPath_ + "' to '" + targetPath_ + "'");
    }
    committed_ = true;
    syncDirectory(directoryOf(targetPath_));
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    AtomicFileWriter writer(path);
    write(writer.stream());
    writer.commit();
}

} // namespace vgyro
