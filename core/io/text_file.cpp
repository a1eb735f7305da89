#include "core/io/text_file.hpp"

#include "core/io/csv_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace vgyro {
namespace {

std::string systemErrorText(int errorNumber) {
    return std::generic_category().message(errorNumber);
}

// The bytes one read(2)-like call gives (0 at the end of the file), called again when a
// signal interrupts it.
template <typename Read> std::size_t readOnce(const std::string& path, const Read& read) {
    for (;;) {
        const ssize_t count = read();
        if (count >= 0) {
            return static_cast<std::size_t>(count);
        }
        if (errno != EINTR) {
            throw CsvError(path, 0, 0, "cannot read: " + systemErrorText(errno));
        }
    }
}

} // namespace

TextFile::TextFile(const std::string& path)
    : path_(path)
    , fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ < 0) {
        throw CsvError(path, 0, 0, "cannot open: " + systemErrorText(errno));
    }
    struct stat info {};
    if (::fstat(fd_, &info) != 0) {
        const int error = errno;
        ::close(fd_);
        throw CsvError(path, 0, 0, "cannot stat: " + systemErrorText(error));
    }
    regular_ = S_ISREG(info.st_mode);
    sizeBytes_ = regular_ ? static_cast<std::size_t>(info.st_size) : 0;
}

TextFile::~TextFile() {
    ::close(fd_);
}

std::size_t TextFile::readAt(std::size_t offset, char* buffer, std::size_t bytes) const {
    std::size_t done = 0;
    while (done < bytes) {
        const std::size_t count = readOnce(path_, [&] {
            return ::pread(fd_, buffer + done, bytes - done, static_cast<off_t>(offset + done));
        });
        if (count == 0) {
            break;
        }
        done += count;
    }
    return done;
}

std::string TextFile::readAll() const {
    std::string content(64U << 10U, '\0');
    std::size_t done = 0;
    for (;;) {
        if (done == content.size()) {
            content.resize(2 * content.size());
        }
        const std::size_t count = readOnce(
            path_, [&] { return ::read(fd_, content.data() + done, content.size() - done); });
        if (count == 0) {
            break;
        }
        done += count;
    }
    content.resize(done);
    return content;
}

LineBlocks::LineBlocks(const TextFile& file, std::size_t beginOffset, std::size_t blockBytes)
    : file_(file)
    , blockBytes_(std::max<std::size_t>(blockBytes, 1))
    , bufferOffset_(beginOffset)
    , readOffset_(beginOffset) {}

bool LineBlocks::next(std::string_view& lines) {
    // The line cut by the last block moves to the front.
    std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(handedOut_),
              buffer_.begin() + static_cast<std::ptrdiff_t>(buffered_), buffer_.begin());
    buffered_ -= handedOut_;
    bufferOffset_ += handedOut_;
    handedOut_ = 0;
    for (;;) {
        if (atEnd_) {
            if (buffered_ == 0) {
                return false;
            }
            handedOut_ = buffered_; // the last line, without a line break
            lines = {buffer_.data(), buffered_};
            return true;
        }
        const std::size_t searchFrom = buffered_; // the carried part has no line break
        buffer_.resize(std::max(buffer_.size(), buffered_ + blockBytes_));
        const std::size_t count =
            file_.readAt(readOffset_, buffer_.data() + buffered_, blockBytes_);
        readOffset_ += count;
        buffered_ += count;
        atEnd_ = count < blockBytes_;
        const std::string_view fresh(buffer_.data() + searchFrom, buffered_ - searchFrom);
        const std::size_t lastBreak = fresh.rfind('\n');
        if (lastBreak != std::string_view::npos) {
            handedOut_ = searchFrom + lastBreak + 1;
            lines = {buffer_.data(), handedOut_};
            return true;
        }
    }
}

} // namespace vgyro
