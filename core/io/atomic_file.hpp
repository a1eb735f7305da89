#pragma once
// Writing a file so that readers see either the old content or the complete new content,
// never a half-written file: write a temporary file next to the target, then fsync and
// rename it over the target.

#include <functional>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace vgyro {

// std::streambuf over a POSIX file descriptor that remembers the first write error, so
// the owner can report it with its errno instead of a bare "stream failed".
class FdStreamBuf : public std::streambuf {
public:
    explicit FdStreamBuf(int fd);
    // errno of the first failed write, 0 if every write succeeded.
    int writeError() const { return writeError_; }

protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* data, std::streamsize count) override;
    int sync() override;

private:
    bool flushBuffer();
    bool writeAll(const char* data, std::size_t count);

    int fd_;
    int writeError_ = 0;
    std::vector<char> buffer_;
};

class AtomicFileWriter {
public:
    // Creates "<targetPath>.tmp.XXXXXX" in the target's directory (same file system, so
    // the final rename is atomic). Throws std::system_error (a std::runtime_error) naming
    // the path when it cannot be created.
    explicit AtomicFileWriter(std::string targetPath);
    // Removes the temporary file unless commit() succeeded; the target is left untouched.
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    std::ostream& stream() { return stream_; }
    const std::string& targetPath() const { return targetPath_; }
    const std::string& temporaryPath() const { return temporaryPath_; }

    // Flushes, fsyncs and closes the temporary file, renames it onto the target and syncs
    // the directory. Throws std::system_error with the path and the system's reason on any
    // failure (the target then keeps its previous content), std::logic_error when called
    // twice.
    void commit();

private:
    std::string targetPath_;
    std::string temporaryPath_;
    int fd_;
    FdStreamBuf buffer_;
    std::ostream stream_;
    bool committed_ = false;
};

// Calls write(stream) on an AtomicFileWriter for path and commits. If write throws, the
// exception propagates and the target keeps its previous content.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

} // namespace vgyro
