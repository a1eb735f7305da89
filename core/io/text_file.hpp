#pragma once
// Reading a text file in blocks of whole lines, so a large file is parsed without holding
// its text in memory: a line cut by a block boundary is carried into the next block.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace vgyro {

// Lines longer than this are an error: a recording's line holds a few hundred bytes, and a
// file without line breaks (binary data, /dev/zero) would otherwise be read whole.
inline constexpr std::size_t kMaxLineBytes = 1U << 20U;
// The message for a line over kMaxLineBytes.
std::string overlongLineMessage();

// True when the first line break in text is a lone CR (classic Mac OS line ends); such
// text is read with every CR taken as a line feed.
bool hasCrLineEnds(std::string_view text);
void crToLf(char* text, std::size_t bytes);

// Why text that starts with head is not UTF-8 or ASCII text: UTF-16 (with or without a
// byte order mark) or a NUL byte, with the 1-based line and column of the NUL (0 for
// UTF-16). nullopt for text.
struct EncodingProblem {
    std::size_t line = 0;
    std::size_t column = 0;
    std::string message;
};
std::optional<EncodingProblem> encodingProblem(std::string_view head);

// An open file for reading; errors are CsvErrors naming the path. A regular file whose
// first line break is a lone CR reads with LF line breaks instead.
class TextFile {
public:
    explicit TextFile(const std::string& path);
    ~TextFile();
    TextFile(const TextFile&) = delete;
    TextFile& operator=(const TextFile&) = delete;

    const std::string& path() const { return path_; }
    // A regular file can be read at any offset and more than once; a pipe cannot.
    bool isRegular() const { return regular_; }
    std::size_t sizeBytes() const { return sizeBytes_; }

    // Reads up to bytes bytes at offset into buffer; fewer only at the end of the file.
    std::size_t readAt(std::size_t offset, char* buffer, std::size_t bytes) const;
    // The rest of the file from the current position, for files that are not regular.
    // Throws CsvError as soon as a line grows over kMaxLineBytes, so a stream without line
    // breaks ends in bounded memory.
    std::string readAll() const;

private:
    std::size_t readRawAt(std::size_t offset, char* buffer, std::size_t bytes) const;

    std::string path_;
    int fd_;
    bool regular_ = false;
    bool crLineEnds_ = false;
    std::size_t sizeBytes_ = 0;
};

// The lines of a regular file from an offset on, in blocks of about blockBytes that end
// after a line break (or at the end of the file). A line longer than a block grows the
// block until it fits, up to kMaxLineBytes: a longer one is a CsvError naming its line
// (firstLineNumber is the number of the line at beginOffset).
class LineBlocks {
public:
    LineBlocks(const TextFile& file, std::size_t beginOffset, std::size_t blockBytes,
               std::size_t firstLineNumber);

    // The next block of whole lines; false after the end of the file.
    bool next(std::string_view& lines);
    // The file offset of the block next() returned last.
    std::size_t offset() const { return bufferOffset_; }

private:
    const TextFile& file_;
    std::size_t blockBytes_;
    std::string buffer_;
    std::size_t buffered_ = 0;  // bytes of the file in buffer_
    std::size_t handedOut_ = 0; // bytes of buffer_ returned by next()
    std::size_t bufferOffset_;  // file offset of buffer_[0]
    std::size_t readOffset_;    // file offset of the next read
    std::size_t lineNumber_;    // of the line at bufferOffset_
    bool atEnd_ = false;
};

} // namespace vgyro
