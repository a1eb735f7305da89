#include "core/io/text_file.hpp"

#include "core/io/csv_reader.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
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

// memchr from one line feed to the next: std::count is a byte loop at -O2, and this runs
// over every block of a file twice.
std::size_t countLineFeeds(std::string_view text) {
    std::size_t count = 0;
    const char* const end = text.data() + text.size();
    for (const char* p = text.data(); p != end; ++count, ++p) {
        p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
        if (p == nullptr) {
            break;
        }
    }
    return count;
}

// UTF-16 text of mostly ASCII characters has a NUL in every other byte.
bool looksLikeUtf16(std::string_view head) {
    const std::size_t sample = std::min<std::size_t>(head.size(), 512) & ~std::size_t{1};
    std::size_t evenNuls = 0;
    std::size_t oddNuls = 0;
    for (std::size_t i = 0; i < sample; ++i) {
        if (head[i] == '\0') {
            ++(i % 2 == 0 ? evenNuls : oddNuls);
        }
    }
    const std::size_t pairs = sample / 2;
    return pairs > 0 && (std::min(evenNuls, oddNuls) == 0) &&
           std::max(evenNuls, oddNuls) * 4 >= pairs * 3;
}

} // namespace

std::string overlongLineMessage() {
    return "line longer than 1 MiB (" + std::to_string(kMaxLineBytes) +
           " bytes): not a line-by-line text recording";
}

bool hasCrLineEnds(std::string_view text) {
    const std::size_t lineBreak = text.find_first_of("\r\n");
    return lineBreak != std::string_view::npos && text[lineBreak] == '\r' &&
           lineBreak + 1 < text.size() && text[lineBreak + 1] != '\n';
}

void crToLf(char* text, std::size_t bytes) {
    std::replace(text, text + bytes, '\r', '\n');
}

std::optional<EncodingProblem> encodingProblem(std::string_view head) {
    if (head.starts_with("\xFF\xFE") || head.starts_with("\xFE\xFF") || looksLikeUtf16(head)) {
        return EncodingProblem{0, 0, "UTF-16 text; save as UTF-8"};
    }
    const std::size_t nul = head.find('\0');
    if (nul == std::string_view::npos) {
        return std::nullopt;
    }
    const std::size_t lineStart = head.rfind('\n', nul) + 1; // npos + 1 = 0
    return EncodingProblem{countLineFeeds(head.substr(0, nul)) + 1, nul - lineStart + 1,
                           "a NUL byte: binary data, not text"};
}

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
    if (regular_) {
        std::string head(std::min<std::size_t>(sizeBytes_, 64U << 10U), '\0');
        head.resize(readRawAt(0, head.data(), head.size()));
        crLineEnds_ = hasCrLineEnds(head);
    }
}

TextFile::~TextFile() {
    ::close(fd_);
}

std::size_t TextFile::readAt(std::size_t offset, char* buffer, std::size_t bytes) const {
    const std::size_t done = readRawAt(offset, buffer, bytes);
    if (crLineEnds_) {
        crToLf(buffer, done);
    }
    return done;
}

std::size_t TextFile::readRawAt(std::size_t offset, char* buffer, std::size_t bytes) const {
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
    std::size_t lineStart = 0; // of the line being read
    std::size_t lineNumber = 1;
    for (;;) {
        if (done == content.size()) {
            content.resize(2 * content.size());
        }
        const std::size_t count = readOnce(
            path_, [&] { return ::read(fd_, content.data() + done, content.size() - done); });
        if (count == 0) {
            break;
        }
        for (std::size_t i = done; i < done + count; ++i) {
            if (content[i] == '\n' || content[i] == '\r') {
                if (content[i] == '\n') {
                    ++lineNumber;
                }
                lineStart = i + 1;
            }
        }
        done += count;
        if (done - lineStart > kMaxLineBytes) {
            throw CsvError(path_, lineNumber, 0, overlongLineMessage());
        }
    }
    content.resize(done);
    if (hasCrLineEnds(content)) {
        crToLf(content.data(), content.size());
    }
    return content;
}

LineBlocks::LineBlocks(const TextFile& file, std::size_t beginOffset, std::size_t blockBytes,
                       std::size_t firstLineNumber)
    : file_(file)
    , blockBytes_(std::max<std::size_t>(blockBytes, 1))
    , bufferOffset_(beginOffset)
    , readOffset_(beginOffset)
    , lineNumber_(firstLineNumber) {}

bool LineBlocks::next(std::string_view& lines) {
    // The line cut by the last block moves to the front.
    std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(handedOut_),
              buffer_.begin() + static_cast<std::ptrdiff_t>(buffered_), buffer_.begin());
    lineNumber_ += countLineFeeds({buffer_.data(), handedOut_});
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
        if (buffered_ > kMaxLineBytes) {
            throw CsvError(file_.path(), lineNumber_, 0, overlongLineMessage());
        }
    }
}

} // namespace vgyro
