#include "core/io/mat_structure.hpp"

#include "core/io/mat_file.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>
#include <zlib.h>

namespace vgyro {
namespace {

// MAT v5 data types (the tag's type field) and array classes (the array flags' low byte).
enum : std::uint32_t {
    miINT8 = 1,
    miUINT8 = 2,
    miINT16 = 3,
    miUINT16 = 4,
    miINT32 = 5,
    miUINT32 = 6,
    miSINGLE = 7,
    miDOUBLE = 9,
    miINT64 = 12,
    miUINT64 = 13,
    miMATRIX = 14,
    miCOMPRESSED = 15,
    miUTF8 = 16,
    miUTF16 = 17,
    miUTF32 = 18,
};
enum : std::uint32_t {
    mxCELL = 1,
    mxSTRUCT = 2,
    mxOBJECT = 3,
    mxCHAR = 4,
    mxSPARSE = 5,
    mxDOUBLE = 6,
    mxUINT64 = 15,
    mxFUNCTION = 16,
    mxOPAQUE = 17,
};
constexpr std::uint32_t kComplexFlag = 0x0800;
constexpr std::size_t kV5HeaderBytes = 128;
constexpr std::size_t kTagBytes = 8;
constexpr int kMaxNesting = 32; // cells in cells in structs...; matio recurses on each
constexpr std::size_t kMaxRank = 32;

// Bytes per element of a numeric or character data type; nullopt for the others.
std::optional<std::uint64_t> elementBytes(std::uint32_t type) {
    switch (type) {
    case miINT8:
    case miUINT8:
    case miUTF8: // at least one byte per character
        return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
        return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
    case miUTF32:
        return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
        return 8;
    default:
        return std::nullopt;
    }
}

bool isNumericType(std::uint32_t type) {
    return elementBytes(type) && type != miUTF8 && type != miUTF16 && type != miUTF32;
}

// a * b, or nullopt when it overflows 64 bits.
std::optional<std::uint64_t> product(std::uint64_t a, std::uint64_t b) {
    std::uint64_t result = 0;
    if (__builtin_mul_overflow(a, b, &result)) {
        return std::nullopt;
    }
    return result;
}

std::uint64_t padded8(std::uint64_t bytes) {
    return (bytes + 7) / 8 * 8;
}

std::uint32_t swapped(std::uint32_t value) {
    return __builtin_bswap32(value);
}

// The bytes of one element, read in order: the file itself, or the inflated stream of a
// compressed element. read and skip return false when the stream ends first.
class ByteStream {
public:
    virtual ~ByteStream() = default;
    virtual bool read(void* out, std::uint64_t bytes) = 0;
    virtual bool skip(std::uint64_t bytes) = 0;
};

class FileStream : public ByteStream {
public:
    FileStream(std::ifstream& in, std::uint64_t offset, std::uint64_t fileBytes)
        : in_(in)
        , position_(offset)
        , fileBytes_(fileBytes) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(offset));
    }

    bool read(void* out, std::uint64_t bytes) override {
        if (bytes > fileBytes_ - position_) {
            return false;
        }
        in_.read(static_cast<char*>(out), static_cast<std::streamsize>(bytes));
        position_ += bytes;
        return static_cast<std::uint64_t>(in_.gcount()) == bytes;
    }

    bool skip(std::uint64_t bytes) override {
        if (bytes > fileBytes_ - position_) {
            return false;
        }
        position_ += bytes;
        in_.seekg(static_cast<std::streamoff>(position_));
        return static_cast<bool>(in_);
    }

private:
    std::ifstream& in_;
    std::uint64_t position_;
    std::uint64_t fileBytes_;
};

// Inflates compressedBytes bytes of the file from the current position, in chunks, so a
// large compressed variable is checked in bounded memory.
class InflateStream : public ByteStream {
public:
    InflateStream(std::ifstream& in, std::uint64_t offset, std::uint64_t compressedBytes)
        : in_(in)
        , compressedLeft_(compressedBytes) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(offset));
        ok_ = inflateInit(&z_) == Z_OK;
    }
    ~InflateStream() override { inflateEnd(&z_); }
    InflateStream(const InflateStream&) = delete;
    InflateStream& operator=(const InflateStream&) = delete;

    bool read(void* out, std::uint64_t bytes) override {
        auto* next = static_cast<unsigned char*>(out);
        while (bytes > 0) {
            const auto chunk = static_cast<uInt>(std::min<std::uint64_t>(bytes, 1u << 30));
            if (!inflateInto(next, chunk)) {
                return false;
            }
            next += chunk;
            bytes -= chunk;
        }
        return true;
    }

    bool skip(std::uint64_t bytes) override {
        std::array<unsigned char, 1 << 16> scratch;
        while (bytes > 0) {
            const auto chunk = static_cast<uInt>(std::min<std::uint64_t>(bytes, scratch.size()));
            if (!inflateInto(scratch.data(), chunk)) {
                return false;
            }
            bytes -= chunk;
        }
        return true;
    }

    // zlib's reason when the compressed data are damaged rather than short.
    const std::string& damage() const { return damage_; }

private:
    bool inflateInto(unsigned char* out, uInt bytes) {
        z_.next_out = out;
        z_.avail_out = bytes;
        while (ok_ && z_.avail_out > 0) {
            if (z_.avail_in == 0) {
                if (compressedLeft_ == 0) {
                    return false;
                }
                const auto chunk = std::min<std::uint64_t>(compressedLeft_, input_.size());
                in_.read(reinterpret_cast<char*>(input_.data()),
                         static_cast<std::streamsize>(chunk));
                if (static_cast<std::uint64_t>(in_.gcount()) != chunk) {
                    return false;
                }
                compressedLeft_ -= chunk;
                z_.next_in = input_.data();
                z_.avail_in = static_cast<uInt>(chunk);
            }
            const int status = inflate(&z_, Z_NO_FLUSH);
            if (status == Z_STREAM_END) {
                return z_.avail_out == 0;
            }
            if (status != Z_OK && status != Z_BUF_ERROR) {
                damage_ = z_.msg ? z_.msg : "inflate failed";
                ok_ = false;
            }
        }
        return ok_;
    }

    std::ifstream& in_;
    std::uint64_t compressedLeft_;
    z_stream z_{};
    bool ok_ = false;
    std::array<unsigned char, 1 << 16> input_{};
    std::string damage_;
};

struct SubElement {
    std::uint32_t type = 0;
    std::uint64_t bytes = 0;         // the data's size, without the padding
    std::array<char, 4> smallData{}; // the data of a small element (at most 4 bytes)
    bool small = false;
};

// Walks one miMATRIX element (and the matrices inside it) over a stream, checking every
// sub-element against the bytes its parent has left.
class MatrixChecker {
public:
    MatrixChecker(const std::string& path, ByteStream& stream, bool swap)
        : path_(path)
        , stream_(stream)
        , swap_(swap) {}

    // The variable's name, once its name element was read; "" before.
    const std::string& variable() const { return variable_; }

    // Checks a matrix of `bytes` bytes; `where` names it in messages ("", "x", "x{3}").
    void check(std::uint64_t bytes, const std::string& where, int depth) {
        if (bytes == 0) { // an empty cell element or struct field
            return;
        }
        if (depth > kMaxNesting) {
            fail(where, "nested deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        std::uint64_t left = bytes;
        const SubElement flags = next(left, where, "array flags");
        if ((flags.type != miUINT32 && flags.type != miINT32) || flags.bytes != 8) {
            fail(where, "damaged: array flags are not 8 bytes of miUINT32");
        }
        std::array<std::uint32_t, 2> flagWords{};
        readData(flags, left, flagWords.data(), where);
        const std::uint32_t arrayClass = word(flagWords[0]) & 0xFF;
        const bool complex = (word(flagWords[0]) & kComplexFlag) != 0;
        if (arrayClass == mxOPAQUE) {
            fail(where, "is a MATLAB object (opaque class), which vgyro cannot read; save "
                        "its data as numeric arrays");
        }
        if (arrayClass < mxCELL || arrayClass > mxFUNCTION) {
            fail(where, "damaged: unknown array class " + std::to_string(arrayClass));
        }
        const std::uint64_t count = elementCountOf(dimensions(left, where), where);
        const std::string name = text(next(left, where, "name"), left, where, "name");
        const std::string here = depth == 0 ? name : where;
        if (depth == 0) {
            variable_ = name;
        }
        switch (arrayClass) {
        case mxCELL:
        case mxFUNCTION:
            children(count, left, here, depth);
            break;
        case mxSTRUCT:
            fields(count, left, here, depth);
            break;
        case mxOBJECT:
            text(next(left, here, "class name"), left, here, "class name");
            fields(count, left, here, depth);
            break;
        case mxSPARSE:
            for (const char* part : {"row indices", "column indices", "values"}) {
                skipData(next(left, here, part), left, here);
            }
            if (complex) {
                skipData(next(left, here, "imaginary values"), left, here);
            }
            break;
        default: // char and the numeric classes
            numericData(count, left, here, "data", arrayClass == mxCHAR);
            if (complex) {
                numericData(count, left, here, "imaginary data", arrayClass == mxCHAR);
            }
        }
        // What follows the last sub-element is never read; matio's compressed writer even
        // leaves out the last padding, so a stream may end here.
        stream_.skip(left);
    }

private:
    std::uint32_t word(std::uint32_t value) const { return swap_ ? swapped(value) : value; }

    [[noreturn]] void fail(const std::string& where, const std::string& message) const {
        throw MatError(path_, where.empty() ? variable_ : where, message);
    }

    [[noreturn]] void truncated(const std::string& where) const {
        fail(where, "truncated: the file ends inside this variable's data");
    }

    // The next sub-element's tag; its data follow in the stream.
    SubElement next(std::uint64_t& left, const std::string& where, const std::string& what) {
        if (left < kTagBytes) {
            fail(where, "damaged: no room for its " + what + " (" + std::to_string(left) +
                            " bytes left of the element)");
        }
        std::array<std::uint32_t, 2> tag{};
        if (!stream_.read(tag.data(), kTagBytes)) {
            truncated(where);
        }
        left -= kTagBytes;
        SubElement element;
        element.type = word(tag[0]);
        if ((element.type >> 16) != 0) { // small data element: size and type in one word
            element.small = true;
            element.bytes = element.type >> 16;
            element.type &= 0xFFFF;
            std::memcpy(element.smallData.data(), &tag[1], 4);
            if (element.bytes > 4) {
                fail(where, "damaged: its " + what + " is a small element of " +
                                std::to_string(element.bytes) + " bytes (at most 4)");
            }
            return element;
        }
        element.bytes = word(tag[1]);
        if (padded8(element.bytes) > left) {
            fail(where, "damaged: its " + what + " needs " +
                            std::to_string(padded8(element.bytes)) + " bytes, the element has " +
                            std::to_string(left) + " left");
        }
        return element;
    }

    void readData(const SubElement& element, std::uint64_t& left, void* out,
                  const std::string& where) {
        if (element.small) {
            std::memcpy(out, element.smallData.data(), element.bytes);
            return;
        }
        if (!stream_.read(out, element.bytes)) {
            truncated(where);
        }
        skipPadding(element);
        left -= padded8(element.bytes);
    }

    void skipData(const SubElement& element, std::uint64_t& left, const std::string& where) {
        if (!element.small) {
            if (!stream_.skip(element.bytes)) {
                truncated(where);
            }
            skipPadding(element);
            left -= padded8(element.bytes);
        }
    }

    // A stream may end inside the last padding (see check); a missing sub-element after
    // it still fails when it is read.
    void skipPadding(const SubElement& element) {
        stream_.skip(padded8(element.bytes) - element.bytes);
    }

    std::vector<std::uint32_t> dimensions(std::uint64_t& left, const std::string& where) {
        const SubElement dims = next(left, where, "dimensions");
        const std::size_t rank = static_cast<std::size_t>(dims.bytes / 4);
        if (dims.type != miINT32 || dims.bytes % 4 != 0 || rank < 2 || rank > kMaxRank) {
            fail(where, "damaged: dimensions are not 2 to " + std::to_string(kMaxRank) +
                            " miINT32 values");
        }
        std::vector<std::uint32_t> values(rank);
        readData(dims, left, values.data(), where);
        for (std::uint32_t& value : values) {
            value = word(value);
            if (value > static_cast<std::uint32_t>(INT32_MAX)) {
                fail(where, "damaged: a negative dimension");
            }
        }
        return values;
    }

    std::uint64_t elementCountOf(const std::vector<std::uint32_t>& dims,
                                 const std::string& where) const {
        std::uint64_t count = 1;
        for (const std::uint32_t dim : dims) {
            const std::optional<std::uint64_t> next = product(count, dim);
            if (!next) {
                fail(where, "damaged: dimensions overflow");
            }
            count = *next;
        }
        return count;
    }

    std::string text(const SubElement& element, std::uint64_t& left, const std::string& where,
                     const std::string& what) {
        if (element.type != miINT8) { // matio reads no other names
            fail(where, "damaged: its " + what + " is not miINT8 text");
        }
        std::string value(element.bytes, '\0');
        readData(element, left, value.data(), where);
        return value.substr(0, value.find('\0'));
    }

    void numericData(std::uint64_t count, std::uint64_t& left, const std::string& where,
                     const std::string& what, bool characters) {
        const SubElement data = next(left, where, what);
        const std::optional<std::uint64_t> unit = elementBytes(data.type);
        if (!unit || (!characters && !isNumericType(data.type))) {
            fail(where, "damaged: its " + what + " has storage type " + std::to_string(data.type) +
                            ", expected a numeric type");
        }
        const std::optional<std::uint64_t> needed = product(count, *unit);
        if (!needed || *needed > data.bytes) {
            fail(where, "truncated: its " + std::to_string(count) + " elements need " +
                            (needed ? std::to_string(*needed) : std::string("more than 2^64")) +
                            " bytes, its " + what + " has " + std::to_string(data.bytes));
        }
        skipData(data, left, where);
    }

    // `count` matrices, each a sub-element of its own.
    void children(std::uint64_t count, std::uint64_t& left, const std::string& where, int depth) {
        if (count > left / kTagBytes) {
            fail(where, "damaged: " + std::to_string(count) + " elements need at least " +
                            std::to_string(count) + " x 8 bytes, the element has " +
                            std::to_string(left));
        }
        for (std::uint64_t i = 0; i < count; ++i) {
            const SubElement child = next(left, where, "element " + std::to_string(i + 1));
            if (child.type != miMATRIX || child.small) {
                fail(where, "damaged: element " + std::to_string(i + 1) + " is not a matrix");
            }
            left -= padded8(child.bytes);
            check(child.bytes, where + "{" + std::to_string(i + 1) + "}", depth + 1);
            skipPadding(child);
        }
    }

    void fields(std::uint64_t count, std::uint64_t& left, const std::string& where, int depth) {
        const SubElement lengthElement = next(left, where, "field name length");
        std::int32_t nameLength = 0;
        // matio reads the length as a small element only (as MATLAB writes it): a long one
        // would put the field names elsewhere for matio than for this check.
        if (lengthElement.type != miINT32 || lengthElement.bytes != 4 || !lengthElement.small) {
            fail(where, "damaged: its field name length is not one small miINT32 element");
        }
        readData(lengthElement, left, &nameLength, where);
        nameLength = static_cast<std::int32_t>(word(static_cast<std::uint32_t>(nameLength)));
        const SubElement names = next(left, where, "field names");
        if (nameLength <= 0 || names.bytes % static_cast<std::uint64_t>(nameLength) != 0) {
            fail(where, "damaged: field names of " + std::to_string(names.bytes) +
                            " bytes are not a whole number of " + std::to_string(nameLength) +
                            "-byte names");
        }
        std::string nameBytes(names.bytes, '\0');
        readData(names, left, nameBytes.data(), where);
        const std::uint64_t fieldCount = names.bytes / static_cast<std::uint64_t>(nameLength);
        const std::optional<std::uint64_t> total = product(count, fieldCount);
        if (!total) {
            fail(where, "damaged: dimensions overflow");
        }
        children(*total, left, where, depth);
    }

    const std::string& path_;
    ByteStream& stream_;
    bool swap_;
    std::string variable_;
};

std::string offsetText(std::uint64_t offset) {
    return "byte " + std::to_string(offset);
}

void checkV5(const std::string& path, std::ifstream& in, std::uint64_t fileBytes, bool swap) {
    std::uint64_t offset = kV5HeaderBytes;
    std::string previous;
    while (offset < fileBytes) {
        const std::string after = previous.empty() ? "" : " (after variable '" + previous + "')";
        std::array<std::uint32_t, 2> tag{};
        FileStream file(in, offset, fileBytes);
        if (!file.read(tag.data(), kTagBytes)) {
            throw MatError(path, "",
                           "truncated at " + offsetText(offset) + after + ": a variable's tag " +
                               "needs 8 bytes, the file has " + std::to_string(fileBytes - offset));
        }
        const std::uint32_t type = swap ? swapped(tag[0]) : tag[0];
        const std::uint64_t bytes = swap ? swapped(tag[1]) : tag[1];
        const std::uint64_t end = offset + kTagBytes + bytes;
        if (bytes == 0 && (type == miMATRIX || type == miCOMPRESSED)) {
            // matio would read the next element's bytes as this variable's header
            throw MatError(path, "",
                           "damaged at " + offsetText(offset) + after +
                               ": an empty variable element");
        }
        if (type == miMATRIX) {
            MatrixChecker checker(path, file, swap);
            try {
                checker.check(std::min(bytes, fileBytes - offset - kTagBytes), "", 0);
            } catch (const MatError&) {
                if (end <= fileBytes) {
                    throw;
                }
            }
            if (end > fileBytes) { // named when the name is still in the file
                throw MatError(path, checker.variable(),
                               (checker.variable().empty()
                                    ? "truncated: the variable at " + offsetText(offset) + after
                                    : std::string("truncated:")) +
                                   " needs " + std::to_string(end) + " bytes, the file has " +
                                   std::to_string(fileBytes));
            }
            previous = checker.variable();
        } else if (type == miCOMPRESSED) {
            if (end > fileBytes) {
                throw MatError(path, "",
                               "truncated: the compressed variable at " + offsetText(offset) +
                                   after + " needs " + std::to_string(end) +
                                   " bytes, the file has " + std::to_string(fileBytes));
            }
            InflateStream inflated(in, offset + kTagBytes, bytes);
            std::array<std::uint32_t, 2> inner{};
            MatrixChecker checker(path, inflated, swap);
            const auto compressedProblem = [&](const std::string& what) {
                return MatError(path, checker.variable(),
                                "damaged compressed data at " + offsetText(offset) + after + ": " +
                                    (inflated.damage().empty() ? what : inflated.damage()));
            };
            if (!inflated.read(inner.data(), kTagBytes) ||
                (swap ? swapped(inner[0]) : inner[0]) != miMATRIX) {
                throw compressedProblem("not a compressed matrix");
            }
            if (inner[1] == 0) {
                throw compressedProblem("an empty compressed matrix");
            }
            try {
                checker.check(swap ? swapped(inner[1]) : inner[1], "", 0);
            } catch (const MatError& error) {
                if (!inflated.damage().empty()) {
                    throw compressedProblem("");
                }
                throw;
            }
            previous = checker.variable();
        } else {
            throw MatError(path, "",
                           "damaged at " + offsetText(offset) + after + ": element type " +
                               std::to_string(type) +
                               ", expected a variable (miMATRIX 14 or miCOMPRESSED 15)");
        }
        offset = end;
    }
}

// MAT v4: a sequence of variables, each a 20-byte header (type MOPT, rows, columns,
// imaginary flag, name length), the name and the data. Read the way matio reads them.
void checkV4(const std::string& path, std::ifstream& in, std::uint64_t fileBytes) {
    std::uint64_t offset = 0;
    std::string previous;
    while (offset < fileBytes) {
        const std::string where = previous.empty() ? "" : " after variable '" + previous + "'";
        std::array<std::int32_t, 5> header{};
        FileStream file(in, offset, fileBytes);
        if (!file.read(header.data(), sizeof header)) {
            throw MatError(path, "",
                           offset == 0 ? "not a MAT file (v4, v5, v7 or v7.3)"
                                       : "truncated at " + offsetText(offset) + where +
                                             ": a v4 variable header needs 20 bytes");
        }
        std::int32_t mopt = header[0];
        if (mopt < 0 || mopt > 4052) {
            mopt = static_cast<std::int32_t>(swapped(static_cast<std::uint32_t>(mopt)));
        }
        const int machine = mopt / 1000;
        const int precision = mopt / 10 % 10;
        const int kind = mopt % 10;
        static constexpr std::array<std::uint64_t, 6> kPrecisionBytes{8, 4, 4, 2, 2, 1};
        if (mopt < 0 || mopt > 4052 || machine > 1 || mopt / 100 % 10 != 0 || precision > 5 ||
            kind > 2) {
            throw MatError(path, "",
                           offset == 0 ? "not a MAT file (v4, v5, v7 or v7.3)"
                                       : "damaged at " + offsetText(offset) + where +
                                             ": not a v4 variable header");
        }
        const bool swap = machine == 1; // big-endian data on this little-endian machine
        const auto value = [&](int i) {
            const auto raw = static_cast<std::uint32_t>(header[static_cast<std::size_t>(i)]);
            return static_cast<std::int32_t>(swap ? swapped(raw) : raw);
        };
        const std::int32_t rows = value(1);
        const std::int32_t cols = value(2);
        const std::int32_t nameLength = value(4);
        const bool complex = header[3] != 0; // matio reads this word unswapped
        if (rows < 0 || cols < 0 || nameLength < 1) {
            throw MatError(path, "",
                           "damaged at " + offsetText(offset) + where +
                               ": negative dimensions or an empty name");
        }
        std::string name(static_cast<std::size_t>(std::min<std::uint64_t>(
                             static_cast<std::uint64_t>(nameLength), fileBytes - offset - 20)),
                         '\0');
        file.read(name.data(), name.size());
        name = name.substr(0, name.find('\0'));
        // rows x cols < 2^62, so only the last product can overflow.
        const std::optional<std::uint64_t> dataBytes = product(
            static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) * (complex ? 2 : 1),
            kPrecisionBytes[static_cast<std::size_t>(precision)]);
        const std::uint64_t headerEnd = offset + 20 + static_cast<std::uint64_t>(nameLength);
        if (!dataBytes || *dataBytes > fileBytes || headerEnd + *dataBytes > fileBytes) {
            throw MatError(path, name,
                           "truncated: needs " +
                               (dataBytes ? std::to_string(headerEnd + *dataBytes)
                                          : std::string("more than 2^64")) +
                               " bytes, the file has " + std::to_string(fileBytes));
        }
        const std::uint64_t end = headerEnd + *dataBytes;
        if (kind == 2) { // matio sizes a v4 sparse matrix by its row count, not its data
            throw MatError(path, name, "is a v4 sparse matrix, which vgyro cannot read");
        }
        previous = name;
        offset = end;
    }
}

} // namespace

void checkMatStructure(const std::string& path) {
    std::error_code error;
    const std::uint64_t fileBytes = std::filesystem::file_size(path, error);
    std::ifstream in(path, std::ios::binary);
    if (error || !in) {
        throw MatError(path, "", "cannot be read");
    }
    std::array<char, kV5HeaderBytes> header{};
    in.read(header.data(), header.size());
    const auto headerBytes = static_cast<std::size_t>(in.gcount());
    if (headerBytes < kV5HeaderBytes) {
        if (std::string_view(header.data(), headerBytes).starts_with("MATLAB ")) {
            throw MatError(path, "",
                           "truncated: a MAT header needs 128 bytes, the file has " +
                               std::to_string(fileBytes));
        }
        checkV4(path, in, fileBytes);
        return;
    }
    std::uint16_t version = 0;
    std::uint16_t endian = 0;
    std::memcpy(&version, header.data() + 124, 2);
    std::memcpy(&endian, header.data() + 126, 2);
    const bool swap = endian == 0x494D;
    if (swap) {
        version = static_cast<std::uint16_t>(__builtin_bswap16(version));
    }
    if ((endian == 0x4D49 || swap) && version == 0x0100) {
        checkV5(path, in, fileBytes, swap);
    } else if (!((endian == 0x4D49 || swap) && version == 0x0200)) {
        checkV4(path, in, fileBytes);
    }
}

} // namespace vgyro
