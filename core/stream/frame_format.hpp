#pragma once
// How an array board frames its samples on a byte stream: ASCII lines or binary frames.
// A FrameFormat is a plain value with a one-line text spec (what the GUI and the session
// file store) that parses and prints back to the same value:
//
//   ascii:gyros=6,sep=comma,counter,time,reference,scale=1
//   binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01
//
// ASCII line fields, in this order: [counter] [time s] gyro1..gyroN [reference].
// Binary frame bytes, in this order: sync, [counter], N values, [reference], [checksum];
// the checksum covers the bytes after the sync and before the checksum, and a CRC-16 is
// stored in the frame's byte order.

#include "core/model/recording.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vgyro {

enum class FrameEncoding { Ascii, Binary };
// Space means any run of blanks (spaces or tabs); the other separators are single
// characters with optional blanks around the fields.
enum class FieldSeparator { Comma, Semicolon, Tab, Space };
enum class SampleType { Int16, Int32, Float32 };
enum class ByteOrder { Little, Big };
// Sum8: sum of the bytes modulo 256. Xor8: XOR of the bytes. Crc16: CRC-16/CCITT-FALSE
// (polynomial 0x1021, initial value 0xFFFF, not reflected, no final XOR).
enum class Checksum { None, Sum8, Xor8, Crc16 };

// A spec string that does not parse, or a format that is not valid; the message names the
// key and value and says what is expected.
class FrameFormatError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

inline constexpr int kMaxStreamGyros = kMaxGyroChannels;
inline constexpr int kMaxSyncBytes = 4;

struct FrameFormat {
    FrameEncoding encoding = FrameEncoding::Ascii;
    int gyroCount = 0;
    // deg/s per unit of a gyro or reference field (ASCII number or binary count).
    double scaleDpsPerUnit = 1.0;

    bool hasCounter = false;
    // Width of the sample counter; it wraps modulo 2^counterBits (8, 16 or 32).
    int counterBits = 32;
    bool hasReference = false;

    // ASCII only.
    FieldSeparator separator = FieldSeparator::Comma;
    bool hasTime = false; // device time stamp [s]

    // Binary only.
    SampleType sampleType = SampleType::Int16;
    ByteOrder byteOrder = ByteOrder::Little;
    std::array<std::uint8_t, kMaxSyncBytes> syncBytes{0xAA, 0x55, 0x00, 0x00};
    int syncLength = 2;
    Checksum checksum = Checksum::None;

    // Throws FrameFormatError naming the offending key and value.
    static FrameFormat parse(std::string_view spec);
    // The canonical spec: parse(f.spec()) == f for every valid f. Fields the encoding does
    // not use (the separator of a binary format, the counter width without a counter, sync
    // bytes past syncLength) are not part of it.
    std::string spec() const;
    // Throws FrameFormatError when a field is out of range (gyro count 1..256, counter
    // width, sync length 1..4, scale finite and non-zero, time only in ASCII).
    void validate() const;

    // Binary only: bytes of one whole frame, sync and checksum included.
    std::size_t binaryFrameBytes() const;
    std::size_t binaryValueBytes() const;
    std::size_t checksumBytes() const;
    // ASCII only: fields of one line.
    int asciiFieldCount() const;
    // ASCII only: the default bound on a line's length (generous for 17-digit numbers).
    std::size_t defaultMaxLineBytes() const;

    // Equal when the specs are: two formats that frame the bytes the same way.
    bool operator==(const FrameFormat& other) const { return spec() == other.spec(); }
};

// Spelling of the enumerations in the spec ("comma", "int16", "le", "crc16", ...).
std::string_view specName(FieldSeparator separator);
// The character an ASCII line uses between fields (' ' for Space, where the parser also
// takes any run of blanks).
char separatorCharacter(FieldSeparator separator);
std::string_view specName(SampleType type);
std::string_view specName(ByteOrder order);
std::string_view specName(Checksum checksum);

} // namespace vgyro
