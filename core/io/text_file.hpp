#pragma once
// Reading a text file in blocks of whole lines, so a large file is parsed without holding
// its text in memory: a line cut by a block boundary is carried into the next block.

#include <cstddef>
#include <string>
#include <string_view>

namespace vgyro {

// An open file for reading; errors are CsvErrors naming the path.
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
    std::string readAll() const;

private:
    std::string path_;
    int fd_;
    bool regular_ = false;
    std::size_t sizeBytes_ = 0;
};

// The lines of a regular file from an offset on, in blocks of about blockBytes that end
// after a line break (or at the end of the file). A line longer than a block grows the
// block until it fits.
class LineBlocks {
public:
    LineBlocks(const TextFile& file, std::size_t beginOffset, std::size_t blockBytes);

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
    bool atEnd_ = false;
};

} // namespace vgyro
