// Tests of core/stream: frame format specs, checksums, the frame parser (hand-written byte
// streams with checksums computed by hand or by the bitwise reference below) and the
// encoder.

#include "core/stream/checksum.hpp"
#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_format.hpp"
#include "core/stream/frame_parser.hpp"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace vgyro {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes text(std::string_view characters) {
    return {characters.begin(), characters.end()};
}

Bytes concat(std::initializer_list<Bytes> parts) {
    Bytes all;
    for (const Bytes& part : parts) {
        all.insert(all.end(), part.begin(), part.end());
    }
    return all;
}

// Bit-by-bit CRC-16/CCITT-FALSE straight from its definition, independent of the
// table-driven implementation.
std::uint16_t referenceCrc16(const Bytes& bytes) {
    std::uint16_t crc = 0xFFFF;
    for (const std::uint8_t byte : bytes) {
        crc = static_cast<std::uint16_t>(crc ^ (byte << 8));
        for (int bit = 0; bit < 8; ++bit) {
            crc = static_cast<std::uint16_t>((crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1);
        }
    }
    return crc;
}

struct Parsed {
    SampleBlock block;
    FrameParserStats stats;
    std::string lastProblem;
};

Parsed parseAll(const std::string& spec, const Bytes& bytes, FrameParserOptions options = {}) {
    FrameParser parser(FrameFormat::parse(spec), options);
    Parsed parsed;
    parser.feed(bytes, parsed.block);
    parser.finish(parsed.block);
    parsed.stats = parser.stats();
    parsed.lastProblem = parser.lastProblem();
    return parsed;
}

// Feeds the bytes in the chunks that the cut positions (ascending) delimit.
Parsed parseInPieces(const std::string& spec, const Bytes& bytes,
                     const std::vector<std::size_t>& cuts, FrameParserOptions options = {}) {
    FrameParser parser(FrameFormat::parse(spec), options);
    Parsed parsed;
    std::size_t begin = 0;
    for (const std::size_t cut : cuts) {
        parser.feed(std::span(bytes.data() + begin, cut - begin), parsed.block);
        begin = cut;
    }
    parser.feed(std::span(bytes.data() + begin, bytes.size() - begin), parsed.block);
    parser.finish(parsed.block);
    parsed.stats = parser.stats();
    return parsed;
}

bool sameResult(const Parsed& a, const Parsed& b) {
    const auto statsTuple = [](const FrameParserStats& stats) {
        return std::tuple(stats.bytesIn, stats.framesOk, stats.badFrames, stats.checksumFailures,
                          stats.overlongLines, stats.resyncBytesSkipped, stats.droppedSamples,
                          stats.counterRestarts, stats.boardResets);
    };
    return a.block.ratesDpsValues == b.block.ratesDpsValues &&
           a.block.segmentStarts == b.block.segmentStarts &&
           a.block.sampleIndex == b.block.sampleIndex && a.block.counters == b.block.counters &&
           a.block.deviceTimeS == b.block.deviceTimeS &&
           a.block.referenceDps == b.block.referenceDps &&
           statsTuple(a.stats) == statsTuple(b.stats);
}

void expectSameResult(const Parsed& expected, const Parsed& actual, const std::string& where) {
    SCOPED_TRACE(where);
    EXPECT_EQ(actual.block.ratesDpsValues, expected.block.ratesDpsValues);
    EXPECT_EQ(actual.block.sampleIndex, expected.block.sampleIndex);
    EXPECT_EQ(actual.block.counters, expected.block.counters);
    EXPECT_EQ(actual.block.deviceTimeS, expected.block.deviceTimeS);
    EXPECT_EQ(actual.block.referenceDps, expected.block.referenceDps);
    EXPECT_EQ(actual.stats.bytesIn, expected.stats.bytesIn);
    EXPECT_EQ(actual.stats.framesOk, expected.stats.framesOk);
    EXPECT_EQ(actual.stats.badFrames, expected.stats.badFrames);
    EXPECT_EQ(actual.stats.checksumFailures, expected.stats.checksumFailures);
    EXPECT_EQ(actual.stats.overlongLines, expected.stats.overlongLines);
    EXPECT_EQ(actual.stats.resyncBytesSkipped, expected.stats.resyncBytesSkipped);
    EXPECT_EQ(actual.stats.droppedSamples, expected.stats.droppedSamples);
    EXPECT_EQ(actual.stats.counterRestarts, expected.stats.counterRestarts);
    EXPECT_EQ(actual.block.segmentStarts, expected.block.segmentStarts);
    EXPECT_EQ(actual.stats.boardResets, expected.stats.boardResets);
}

// Every split into two or three pieces (a cut at 0 or at the end gives the two-piece splits)
// and byte-by-byte feeding give
// the result of one whole feed.
void expectChunkingIndependent(const std::string& spec, const Bytes& bytes,
                               FrameParserOptions options = {}) {
    const Parsed whole = parseAll(spec, bytes, options);
    for (std::size_t first = 0; first <= bytes.size(); ++first) {
        for (std::size_t second = first; second <= bytes.size(); ++second) {
            const Parsed pieces = parseInPieces(spec, bytes, {first, second}, options);
            if (!sameResult(whole, pieces)) { // report the first difference only
                expectSameResult(whole, pieces,
                                 "splits at " + std::to_string(first) + ", " +
                                     std::to_string(second));
                return;
            }
        }
    }
    std::vector<std::size_t> everyByte;
    for (std::size_t cut = 1; cut < bytes.size(); ++cut) {
        everyByte.push_back(cut);
    }
    expectSameResult(whole, parseInPieces(spec, bytes, everyByte, options), "byte by byte");
}

// --- checksums ---

TEST(Checksum, Crc16CcittFalseCheckValue) {
    EXPECT_EQ(crc16CcittFalse(text("123456789")), 0x29B1);
    EXPECT_EQ(referenceCrc16(text("123456789")), 0x29B1);
    EXPECT_EQ(crc16CcittFalse({}), 0xFFFF);
}

TEST(Checksum, Crc16AgreesWithBitwiseReference) {
    std::mt19937 random(7);
    for (int length = 0; length < 64; ++length) {
        Bytes bytes(static_cast<std::size_t>(length));
        for (std::uint8_t& byte : bytes) {
            byte = static_cast<std::uint8_t>(random());
        }
        EXPECT_EQ(crc16CcittFalse(bytes), referenceCrc16(bytes)) << "length " << length;
    }
}

TEST(Checksum, SumAndXorByHand) {
    // 0x07 + 0x0A + 0xF6 + 0xFF = 0x206 -> 0x06; 0x0F ^ 0xF0 ^ 0x55 = 0xAA.
    EXPECT_EQ(sum8(Bytes{0x07, 0x0A, 0xF6, 0xFF}), 0x06);
    EXPECT_EQ(xor8(Bytes{0x0F, 0xF0, 0x55}), 0xAA);
    EXPECT_EQ(computeChecksum(Checksum::None, Bytes{1, 2, 3}), 0U);
}

// --- format specs ---

TEST(FrameFormatSpec, ParsesTheDocumentedExamples) {
    const FrameFormat ascii =
        FrameFormat::parse("ascii:gyros=6,sep=comma,counter,time,reference,scale=1");
    EXPECT_EQ(ascii.encoding, FrameEncoding::Ascii);
    EXPECT_EQ(ascii.gyroCount, 6);
    EXPECT_EQ(ascii.separator, FieldSeparator::Comma);
    EXPECT_TRUE(ascii.hasCounter);
    EXPECT_EQ(ascii.counterBits, 32);
    EXPECT_TRUE(ascii.hasTime);
    EXPECT_TRUE(ascii.hasReference);
    EXPECT_EQ(ascii.scaleDpsPerUnit, 1.0);
    EXPECT_EQ(ascii.asciiFieldCount(), 9);

    const FrameFormat binary = FrameFormat::parse(
        "binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01");
    EXPECT_EQ(binary.encoding, FrameEncoding::Binary);
    EXPECT_EQ(binary.gyroCount, 16);
    EXPECT_EQ(binary.sampleType, SampleType::Int16);
    EXPECT_EQ(binary.byteOrder, ByteOrder::Little);
    EXPECT_EQ(binary.syncLength, 2);
    EXPECT_EQ(binary.syncBytes[0], 0xAA);
    EXPECT_EQ(binary.syncBytes[1], 0x55);
    EXPECT_EQ(binary.counterBits, 16);
    EXPECT_EQ(binary.checksum, Checksum::Crc16);
    EXPECT_EQ(binary.scaleDpsPerUnit, 0.01);
    // sync 2 + counter 2 + 16 x 2 + CRC 2
    EXPECT_EQ(binary.binaryFrameBytes(), 38U);
}

TEST(FrameFormatSpec, PrintsCanonicalSpecsThatParseBack) {
    const std::vector<std::string> canonical = {
        "ascii:gyros=6,sep=comma,counter,time,reference,scale=1",
        "ascii:gyros=1,sep=space,scale=0.5",
        "ascii:gyros=3,sep=tab,counter=8,scale=-2",
        "ascii:gyros=256,sep=semicolon,time,scale=1e-05",
        "binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01",
        "binary:gyros=2,type=float32,order=be,sync=A5,reference,checksum=none,scale=1",
        "binary:gyros=4,type=int32,order=be,sync=DEADBEEF,counter=32,checksum=xor,scale=0.001",
        "binary:gyros=4,type=int16,order=le,sync=0102,counter=8,checksum=sum8,scale=1",
    };
    for (const std::string& spec : canonical) {
        const FrameFormat format = FrameFormat::parse(spec);
        EXPECT_EQ(format.spec(), spec);
        EXPECT_EQ(FrameFormat::parse(format.spec()), format);
    }
    // Defaults and any key order print in the canonical form.
    EXPECT_EQ(FrameFormat::parse("ascii:scale=2,gyros=2").spec(),
              "ascii:gyros=2,sep=comma,scale=2");
    EXPECT_EQ(FrameFormat::parse("binary:gyros=2,sync=aa55").spec(),
              "binary:gyros=2,type=int16,order=le,sync=AA55,checksum=none,scale=1");
}

void expectSpecError(const std::string& spec, const std::vector<std::string>& fragments) {
    try {
        FrameFormat::parse(spec);
        ADD_FAILURE() << "no error for " << spec;
    } catch (const FrameFormatError& error) {
        const std::string message = error.what();
        for (const std::string& fragment : fragments) {
            EXPECT_NE(message.find(fragment), std::string::npos)
                << "'" << message << "' lacks '" << fragment << "'";
        }
    }
}

TEST(FrameFormatSpec, ErrorsNameTheKeyAndWhatIsExpected) {
    expectSpecError("serial:gyros=2", {"'serial:gyros=2'", "expected 'ascii:' or 'binary:'"});
    expectSpecError("ascii:sep=comma", {"missing key 'gyros'"});
    expectSpecError("ascii:gyros=0", {"key 'gyros'", "'0'", "1 to 256"});
    expectSpecError("ascii:gyros=257", {"key 'gyros'", "'257'"});
    expectSpecError("ascii:gyros=two", {"key 'gyros'", "'two'"});
    expectSpecError("ascii:gyros=2,gyros=3", {"key 'gyros' is given twice"});
    expectSpecError("ascii:gyros=2,sep=pipe",
                    {"key 'sep'", "'pipe'", "comma, semicolon, tab or space"});
    expectSpecError("ascii:gyros=2,type=int16",
                    {"unknown key 'type' for ascii frames", "gyros, sep"});
    expectSpecError("binary:gyros=2,time", {"unknown key 'time' for binary frames"});
    expectSpecError("binary:gyros=2,type=int8",
                    {"key 'type'", "'int8'", "int16, int32 or float32"});
    expectSpecError("binary:gyros=2,order=little", {"key 'order'", "'little'", "le or be"});
    expectSpecError("binary:gyros=2,sync=AA5", {"key 'sync'", "'AA5'", "hex"});
    expectSpecError("binary:gyros=2,sync=AABBCCDDEE", {"key 'sync'", "1 to 4 bytes"});
    expectSpecError("binary:gyros=2,sync=GG", {"key 'sync'", "'GG'"});
    expectSpecError("binary:gyros=2,sync", {"key 'sync' needs a value"});
    expectSpecError("binary:gyros=2,counter", {"'counter'", "needs a width", "8, 16 or 32"});
    expectSpecError("ascii:gyros=2,counter=12", {"key 'counter'", "'12'", "8, 16 or 32"});
    expectSpecError("binary:gyros=2,checksum=md5",
                    {"key 'checksum'", "'md5'", "none, sum8, xor or crc16"});
    expectSpecError("ascii:gyros=2,scale=0", {"key 'scale'", "'0'", "finite non-zero"});
    expectSpecError("ascii:gyros=2,scale=inf", {"key 'scale'", "'inf'"});
    expectSpecError("ascii:gyros=2,reference=yes", {"key 'reference' takes no value"});
    expectSpecError("ascii:gyros=2,,scale=1", {"empty setting"});
}

TEST(FrameFormatSpec, ValidateRejectsOutOfRangeFields) {
    FrameFormat format;
    format.gyroCount = 2;
    EXPECT_NO_THROW(format.validate());
    format.encoding = FrameEncoding::Binary;
    format.syncLength = 0;
    EXPECT_THROW(format.validate(), FrameFormatError);
    format.syncLength = 1;
    format.hasTime = true;
    EXPECT_THROW(format.validate(), FrameFormatError);
    EXPECT_THROW(FrameParser{format}, FrameFormatError);
}

// --- binary frames, hand-written ---

// gyros=2, int16 big endian, counter 0x0102 = 258, values 1000 and -1000 counts (10 and -10
// deg/s at 0.01 deg/s per count), CRC over 01 02 03 E8 FC 18 = 0x58EA.
const Bytes kBigEndianCrcFrame = {0xAA, 0x55, 0x01, 0x02, 0x03, 0xE8, 0xFC, 0x18, 0x58, 0xEA};
const std::string kBigEndianCrcSpec =
    "binary:gyros=2,type=int16,order=be,sync=AA55,counter=16,checksum=crc16,scale=0.01";
// The same samples little endian (CRC over 02 01 E8 03 18 FC = 0xD331, stored 31 D3), and
// the next one with counter 259 (CRC over 03 01 E8 03 18 FC = 0x9691).
const Bytes kLittleEndianCrcFrame = {0xAA, 0x55, 0x02, 0x01, 0xE8, 0x03, 0x18, 0xFC, 0x31, 0xD3};
const Bytes kLittleEndianCrcFrame2 = {0xAA, 0x55, 0x03, 0x01, 0xE8, 0x03, 0x18, 0xFC, 0x91, 0x96};
const std::string kLittleEndianCrcSpec =
    "binary:gyros=2,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01";

TEST(BinaryFrames, HandWrittenCrcFramesInBothByteOrders) {
    EXPECT_EQ(referenceCrc16({0x01, 0x02, 0x03, 0xE8, 0xFC, 0x18}), 0x58EA);
    EXPECT_EQ(referenceCrc16({0x02, 0x01, 0xE8, 0x03, 0x18, 0xFC}), 0xD331);

    for (const auto& [spec, frame] : {std::pair{kBigEndianCrcSpec, kBigEndianCrcFrame},
                                      std::pair{kLittleEndianCrcSpec, kLittleEndianCrcFrame}}) {
        const Parsed parsed = parseAll(spec, frame);
        EXPECT_EQ(parsed.stats.framesOk, 1U) << spec;
        ASSERT_EQ(parsed.block.sampleCount(), 1) << spec;
        EXPECT_EQ(parsed.block.gyroCount, 2);
        EXPECT_DOUBLE_EQ(parsed.block.ratesDps()(0, 0), 10.0);
        EXPECT_DOUBLE_EQ(parsed.block.ratesDps()(1, 0), -10.0);
        EXPECT_EQ(parsed.block.counters, std::vector<std::uint32_t>{258});
        EXPECT_EQ(parsed.block.sampleIndex, std::vector<std::uint64_t>{0});
        EXPECT_TRUE(parsed.block.deviceTimeS.empty());
        EXPECT_TRUE(parsed.block.referenceDps.empty());
        EXPECT_TRUE(parsed.lastProblem.empty());
    }
    // Read in the wrong byte order, the CRC does not match.
    const Parsed wrongOrder = parseAll(kLittleEndianCrcSpec, kBigEndianCrcFrame);
    EXPECT_EQ(wrongOrder.stats.framesOk, 0U);
    EXPECT_EQ(wrongOrder.stats.checksumFailures, 1U);
}

TEST(BinaryFrames, Sum8FrameWithEightBitCounter) {
    // counter 7, values 10 and -10 counts at 0.5 deg/s per count; sum 07+0A+00+F6+FF = 0x06.
    const Parsed parsed =
        parseAll("binary:gyros=2,type=int16,order=le,sync=AA55,counter=8,checksum=sum8,scale=0.5",
                 {0xAA, 0x55, 0x07, 0x0A, 0x00, 0xF6, 0xFF, 0x06});
    ASSERT_EQ(parsed.block.sampleCount(), 1);
    EXPECT_EQ(parsed.block.ratesDps()(0, 0), 5.0);
    EXPECT_EQ(parsed.block.ratesDps()(1, 0), -5.0);
    EXPECT_EQ(parsed.block.counters, std::vector<std::uint32_t>{7});
}

TEST(BinaryFrames, XorFrameWithReference) {
    // one gyro + reference, int16 le, no counter: 0x0064 = 100, 0xFF9C = -100;
    // XOR 64 ^ 00 ^ 9C ^ FF = 0x07.
    const Parsed parsed =
        parseAll("binary:gyros=1,type=int16,order=le,sync=7E,reference,checksum=xor,scale=0.25",
                 {0x7E, 0x64, 0x00, 0x9C, 0xFF, 0x07});
    ASSERT_EQ(parsed.block.sampleCount(), 1);
    EXPECT_EQ(parsed.block.ratesDps()(0, 0), 25.0);
    EXPECT_EQ(parsed.block.referenceDps, std::vector<double>{-25.0});
    EXPECT_TRUE(parsed.block.counters.empty());
}

TEST(BinaryFrames, Float32InBothByteOrdersAndInt32) {
    // 1.5f = 0x3FC00000, -2.0f = 0xC0000000.
    const Parsed little = parseAll("binary:gyros=2,type=float32,order=le,sync=A5,scale=2",
                                   {0xA5, 0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0xC0});
    ASSERT_EQ(little.block.sampleCount(), 1);
    EXPECT_EQ(little.block.ratesDps()(0, 0), 3.0);
    EXPECT_EQ(little.block.ratesDps()(1, 0), -4.0);
    const Parsed big = parseAll("binary:gyros=2,type=float32,order=be,sync=A5,scale=2",
                                {0xA5, 0x3F, 0xC0, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00});
    ASSERT_EQ(big.block.sampleCount(), 1);
    EXPECT_EQ(big.block.ratesDps()(0, 0), 3.0);
    EXPECT_EQ(big.block.ratesDps()(1, 0), -4.0);
    // 0x000186A0 = 100000, 0xFFFE7960 = -100000 counts at 0.001 deg/s per count.
    const Parsed int32 = parseAll("binary:gyros=2,type=int32,order=be,sync=A5,scale=0.001",
                                  {0xA5, 0x00, 0x01, 0x86, 0xA0, 0xFF, 0xFE, 0x79, 0x60});
    ASSERT_EQ(int32.block.sampleCount(), 1);
    EXPECT_DOUBLE_EQ(int32.block.ratesDps()(0, 0), 100.0);
    EXPECT_DOUBLE_EQ(int32.block.ratesDps()(1, 0), -100.0);
}

TEST(BinaryFrames, NonFiniteFloatIsABadFrame) {
    // A quiet NaN (0x7FC00000) and +inf (0x7F800000) between two good frames of 1.0f.
    const Parsed parsed = parseAll("binary:gyros=1,type=float32,order=be,sync=A5,scale=1",
                                   {0xA5, 0x3F, 0x80, 0x00, 0x00, 0xA5, 0x7F, 0xC0, 0x00, 0x00,
                                    0xA5, 0x7F, 0x80, 0x00, 0x00, 0xA5, 0x3F, 0x80, 0x00, 0x00});
    EXPECT_EQ(parsed.stats.framesOk, 2U);
    EXPECT_EQ(parsed.stats.badFrames, 2U);
    EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(parsed.lastProblem, "byte 10: value 1 of the frame is not finite");
}

TEST(BinaryFrames, GarbageBeforeAndBetweenFramesIsSkipped) {
    // Garbage with a lone first sync byte (AA 00) and a sync byte right before a frame.
    const Bytes stream = concat({{0x00, 0x13, 0xAA, 0x00},
                                 kLittleEndianCrcFrame,
                                 {0x55, 0xAA},
                                 kLittleEndianCrcFrame2,
                                 {0x42}});
    const Parsed parsed = parseAll(kLittleEndianCrcSpec, stream);
    EXPECT_EQ(parsed.stats.framesOk, 2U);
    EXPECT_EQ(parsed.stats.resyncBytesSkipped, 7U);
    EXPECT_EQ(parsed.stats.checksumFailures, 0U);
    EXPECT_EQ(parsed.stats.droppedSamples, 0U);
    EXPECT_EQ(parsed.stats.bytesIn, stream.size());
    EXPECT_EQ(parsed.block.counters, (std::vector<std::uint32_t>{258, 259}));
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1}));
    expectChunkingIndependent(kLittleEndianCrcSpec, stream);
}

TEST(BinaryFrames, BadChecksumIsCountedAndTheNextFrameFound) {
    Bytes corrupted = kLittleEndianCrcFrame2;
    corrupted[4] = 0xE9; // one value bit flipped, CRC left as it was
    // Frames with counters 258, 259 (corrupted), 259 again would be a restart; use 260:
    // CRC over 04 01 E8 03 18 FC.
    const std::uint16_t crc260 = referenceCrc16({0x04, 0x01, 0xE8, 0x03, 0x18, 0xFC});
    const Bytes frame260 = {0xAA,
                            0x55,
                            0x04,
                            0x01,
                            0xE8,
                            0x03,
                            0x18,
                            0xFC,
                            static_cast<std::uint8_t>(crc260 & 0xFF),
                            static_cast<std::uint8_t>(crc260 >> 8)};
    const Bytes stream = concat({kLittleEndianCrcFrame, corrupted, frame260});
    const Parsed parsed = parseAll(kLittleEndianCrcSpec, stream);
    EXPECT_EQ(parsed.stats.framesOk, 2U);
    EXPECT_EQ(parsed.stats.checksumFailures, 1U);
    EXPECT_EQ(parsed.stats.badFrames, 0U);
    EXPECT_EQ(parsed.stats.resyncBytesSkipped, corrupted.size());
    EXPECT_EQ(parsed.stats.droppedSamples, 1U); // counter 259 is missing
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 2}));
    EXPECT_EQ(parsed.lastProblem, "byte 10: checksum mismatch");
    expectChunkingIndependent(kLittleEndianCrcSpec, stream);
}

TEST(BinaryFrames, FalseSyncInGarbageDoesNotHideTheRealFrame) {
    // Garbage AA 55 01 looks like a frame start; the 10 bytes from there fail the CRC
    // (over 01 AA 55 01 02 03 is not E8 FC), and the real frame right after is found.
    const Bytes stream = concat({{0xAA, 0x55, 0x01}, kBigEndianCrcFrame});
    const Parsed parsed = parseAll(kBigEndianCrcSpec, stream);
    EXPECT_EQ(parsed.stats.framesOk, 1U);
    EXPECT_EQ(parsed.stats.checksumFailures, 1U);
    EXPECT_EQ(parsed.stats.resyncBytesSkipped, 3U);
    EXPECT_EQ(parsed.block.counters, std::vector<std::uint32_t>{258});
    expectChunkingIndependent(kBigEndianCrcSpec, stream);
}

TEST(BinaryFrames, SixteenBitCounterWrapsAroundAndCountsDrops) {
    // One int16 gyro, sync A5, counter le: FFFE, FFFF, 0000 (wrap), 0003 (0001, 0002 lost).
    const std::string spec = "binary:gyros=1,type=int16,order=le,sync=A5,counter=16,scale=1";
    const Bytes stream = {0xA5, 0xFE, 0xFF, 0x01, 0x00, 0xA5, 0xFF, 0xFF, 0x02, 0x00,
                          0xA5, 0x00, 0x00, 0x03, 0x00, 0xA5, 0x03, 0x00, 0x04, 0x00};
    const Parsed parsed = parseAll(spec, stream);
    EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{1, 2, 3, 4}));
    EXPECT_EQ(parsed.block.counters, (std::vector<std::uint32_t>{0xFFFE, 0xFFFF, 0, 3}));
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 5}));
    EXPECT_EQ(parsed.stats.droppedSamples, 2U);
    EXPECT_EQ(parsed.stats.counterRestarts, 0U);
    expectChunkingIndependent(spec, stream);
}

TEST(BinaryFrames, IncompleteFrameAtTheEndIsSkippedAtFinish) {
    FrameParser parser(FrameFormat::parse(kBigEndianCrcSpec));
    SampleBlock block;
    parser.feed(concat({kBigEndianCrcFrame, {0xAA, 0x55, 0x01}}), block);
    EXPECT_EQ(block.sampleCount(), 1);
    EXPECT_EQ(parser.stats().resyncBytesSkipped, 0U);
    parser.finish(block);
    EXPECT_EQ(parser.stats().resyncBytesSkipped, 3U);
    EXPECT_EQ(parser.lastProblem(), "byte 10: stream ends inside a frame");
}

// --- ASCII lines, hand-written ---

TEST(AsciiLines, AllFieldsWithScale) {
    const Parsed parsed = parseAll("ascii:gyros=3,sep=comma,counter,time,reference,scale=0.5",
                                   text("12,0.001,2,4,-6,8\n13, 0.002 ,+2e1,4.5,-6,8\r\n"));
    EXPECT_EQ(parsed.stats.framesOk, 2U);
    ASSERT_EQ(parsed.block.sampleCount(), 2);
    EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{1, 2, -3, 10, 2.25, -3}));
    EXPECT_EQ(parsed.block.counters, (std::vector<std::uint32_t>{12, 13}));
    EXPECT_EQ(parsed.block.deviceTimeS, (std::vector<double>{0.001, 0.002}));
    EXPECT_EQ(parsed.block.referenceDps, (std::vector<double>{4, 4}));
    EXPECT_EQ(parsed.stats.badFrames, 0U);
}

TEST(AsciiLines, SeparatorsAndLineEnds) {
    const std::vector<double> expected = {1.5, -2, 3, 4};
    EXPECT_EQ(parseAll("ascii:gyros=2,sep=semicolon", text("1.5;-2\n3 ; 4\n")).block.ratesDpsValues,
              expected);
    EXPECT_EQ(parseAll("ascii:gyros=2,sep=tab", text("1.5\t-2\r\n3\t4\r\n")).block.ratesDpsValues,
              expected);
    EXPECT_EQ(
        parseAll("ascii:gyros=2,sep=space", text("  1.5   -2\n\t3 \t 4  \r")).block.ratesDpsValues,
        expected);
    // Blank lines are no frames; the last line needs no line break at finish().
    const Parsed blank = parseAll("ascii:gyros=2,sep=comma", text("\n\n1.5,-2\n   \n\r\n3,4"));
    EXPECT_EQ(blank.block.ratesDpsValues, expected);
    EXPECT_EQ(blank.stats.framesOk, 2U);
    EXPECT_EQ(blank.stats.badFrames, 0U);
}

TEST(AsciiLines, BadLinesAreCountedWithTheirByteOffset) {
    const std::string spec = "ascii:gyros=2,sep=comma,counter=8";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"1,2", "byte 8: line has 2 fields, expected 3"},
        {"1,2,3,4", "byte 8: line has more than 3 fields, expected 3"},
        {"1,x,3", "byte 10: field 2 'x' is not a number"},
        {"1,2,", "byte 12: field 3 '' is not a number"},
        {"1,nan,3", "byte 10: field 2 'nan' is not finite"},
        {"1,2,-inf", "byte 12: field 3 '-inf' is not finite"},
        {"1,1e999,3", "byte 10: field 2 '1e999' is not a number"},
        {"256,2,3", "byte 8: counter field '256' is not a whole number from 0 to 255"},
        {"-1,2,3", "byte 8: counter field '-1' is not a whole number from 0 to 255"},
        {"1.5,2,3", "byte 8: counter field '1.5' is not a whole number from 0 to 255"},
    };
    for (const auto& [badLine, message] : cases) {
        // a good line of 8 bytes, the bad one, a good one
        const Parsed parsed = parseAll(spec, text("0,10,20\n" + badLine + "\n2,30,40\n"));
        EXPECT_EQ(parsed.stats.framesOk, 2U) << badLine;
        EXPECT_EQ(parsed.stats.badFrames, 1U) << badLine;
        EXPECT_EQ(parsed.lastProblem, message);
        EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{10, 20, 30, 40})) << badLine;
        // The bad line's sample is missing according to the counter.
        EXPECT_EQ(parsed.stats.droppedSamples, 1U) << badLine;
    }
}

TEST(AsciiLines, LongFieldTextIsShortenedInTheMessage) {
    const Parsed parsed = parseAll("ascii:gyros=1", text("abcdefghijklmnopqrstuvwxyz0123456789\n"));
    EXPECT_EQ(parsed.lastProblem, "byte 0: field 1 'abcdefghijklmnopqrstuvwx...' is not a number");
}

TEST(AsciiLines, OverlongLinesAreSkippedToTheNextLineBreak) {
    const std::string spec = "ascii:gyros=2";
    FrameParserOptions options;
    options.maxLineBytes = 16;
    // A 40-byte line, a 17-byte line and a 16-byte line that fits.
    const std::string line17 = "1." + std::string(12, '0') + ",2.";
    const std::string line16 = "1." + std::string(11, '0') + ",2.";
    ASSERT_EQ(line17.size(), 17U);
    const Bytes stream =
        text("1,2\n" + std::string(40, '7') + "\n3,4\n" + line17 + "\n" + line16 + "\n5,6\n");
    const Parsed parsed = parseAll(spec, stream, options);
    EXPECT_EQ(parsed.stats.overlongLines, 2U);
    EXPECT_EQ(parsed.stats.resyncBytesSkipped, 57U);
    EXPECT_EQ(parsed.stats.framesOk, 4U);
    EXPECT_EQ(parsed.stats.badFrames, 0U);
    EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{1, 2, 3, 4, 1, 2, 5, 6}));
    EXPECT_EQ(parsed.lastProblem, "byte 49: line longer than 16 bytes without a line break");
    expectChunkingIndependent(spec, stream, options);
}

TEST(AsciiLines, OverlongLineWithoutEndIsBoundedWhileItStreams) {
    FrameParserOptions options;
    options.maxLineBytes = 32;
    FrameParser parser(FrameFormat::parse("ascii:gyros=1"), options);
    SampleBlock block;
    const std::string noise(100, 'x');
    for (int chunk = 0; chunk < 100; ++chunk) {
        parser.feed(noise, block);
    }
    EXPECT_EQ(parser.stats().overlongLines, 1U);
    EXPECT_EQ(parser.stats().resyncBytesSkipped, 10000U);
    parser.feed(std::string_view("\n7\n"), block);
    EXPECT_EQ(block.ratesDpsValues, std::vector<double>{7});
    EXPECT_EQ(parser.stats().framesOk, 1U);
}

TEST(AsciiLines, EightBitCounterWrapsDropsAndRestarts) {
    const std::string spec = "ascii:gyros=1,counter=8";
    // 254, 255, 0 (wrap), 3 (1 and 2 lost), 3 again (repeat), 0 (restart: a new segment)
    const Bytes stream = text("254,1\n255,2\n0,3\n3,4\n3,5\n0,6\n");
    const Parsed parsed = parseAll(spec, stream);
    EXPECT_EQ(parsed.block.counters, (std::vector<std::uint32_t>{254, 255, 0, 3, 3, 0}));
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 5, 6, 0}));
    EXPECT_EQ(parsed.stats.droppedSamples, 2U);
    EXPECT_EQ(parsed.stats.counterRestarts, 2U);
    EXPECT_EQ(parsed.stats.boardResets, 1U);
    EXPECT_EQ(parsed.block.segmentStarts, std::vector<std::size_t>{5});
    expectChunkingIndependent(spec, stream);
}

// Counter lines "c,rate" for the counter values given, the rate being the line's position.
Bytes counterLines(const std::vector<std::uint32_t>& counters) {
    std::string lines;
    for (std::size_t k = 0; k < counters.size(); ++k) {
        lines += std::to_string(counters[k]) + "," + std::to_string(k) + "\n";
    }
    return text(lines);
}

TEST(BoardReset, SixteenBitWrapGoesOnUnbroken) {
    const std::string spec = "ascii:gyros=1,counter=16";
    // 65533 .. 65535, 0, 1: the counter wraps at 2^16 with nothing lost.
    const Parsed clean = parseAll(spec, counterLines({65533, 65534, 65535, 0, 1}));
    EXPECT_EQ(clean.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
    EXPECT_TRUE(clean.block.segmentStarts.empty());
    EXPECT_EQ(clean.stats.boardResets, 0U);
    EXPECT_EQ(clean.stats.droppedSamples, 0U);
    // 65534, then 1: 65535 and 0 were lost across the wrap, still one segment.
    const Parsed lossy = parseAll(spec, counterLines({65533, 65534, 1, 2}));
    EXPECT_EQ(lossy.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 4, 5}));
    EXPECT_EQ(lossy.stats.droppedSamples, 2U);
    EXPECT_EQ(lossy.stats.boardResets, 0U);
    // 65530, then 0: five frames lost just before the wrap (5 <= kRepeatSpan), not a reset.
    const Parsed lostAtWrap = parseAll(spec, counterLines({65529, 65530, 0}));
    EXPECT_EQ(lostAtWrap.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 7}));
    EXPECT_EQ(lostAtWrap.stats.droppedSamples, 5U);
    EXPECT_EQ(lostAtWrap.stats.boardResets, 0U);
}

TEST(BoardReset, CounterBackToZeroStartsASegment) {
    const std::string spec = "ascii:gyros=1,counter=16";
    // 40000, 40001, then 0, 1: forward by 25534 to 0, far from the wrap: the board restarted.
    const Bytes stream = counterLines({40000, 40001, 0, 1, 2});
    const Parsed parsed = parseAll(spec, stream);
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 0, 1, 2}));
    EXPECT_EQ(parsed.block.segmentStarts, std::vector<std::size_t>{2});
    EXPECT_EQ(parsed.stats.boardResets, 1U);
    EXPECT_EQ(parsed.stats.droppedSamples, 0U); // not 25534 lost samples
    EXPECT_EQ(parsed.stats.framesOk, 5U);
    expectChunkingIndependent(spec, stream);
    // 32-bit: 1000 -> 0 goes backwards to 0; 501 -> 480 back by 21, more than a repeat.
    const std::string wide = "ascii:gyros=1,counter";
    EXPECT_EQ(parseAll(wide, counterLines({999, 1000, 0, 1})).block.segmentStarts,
              std::vector<std::size_t>{2});
    EXPECT_EQ(parseAll(wide, counterLines({500, 501, 480, 481})).block.segmentStarts,
              std::vector<std::size_t>{2});
    // 501 -> 490 back by 11: a repeated or swapped frame, the segment goes on.
    const Parsed swapped = parseAll(wide, counterLines({500, 501, 490, 491}));
    EXPECT_TRUE(swapped.block.segmentStarts.empty());
    EXPECT_EQ(swapped.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 3}));
    EXPECT_EQ(swapped.stats.counterRestarts, 1U);
    EXPECT_EQ(swapped.stats.boardResets, 0U);
}

TEST(BoardReset, DeviceTimeGoingBackStartsASegment) {
    const std::string spec = "ascii:gyros=1,time";
    const Bytes stream = text("100,1\n100.01,2\n0,3\n0.01,4\n0.01,5\n");
    const Parsed parsed = parseAll(spec, stream);
    EXPECT_EQ(parsed.block.segmentStarts, std::vector<std::size_t>{2});
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 0, 1, 2}));
    EXPECT_EQ(parsed.stats.boardResets, 1U); // an equal time stamp is no reset
    expectChunkingIndependent(spec, stream);
}

TEST(BoardReset, BinaryCounterResetAndWrapInEveryChunking) {
    const std::string spec = "binary:gyros=2,type=int16,sync=AA55,counter=8,checksum=crc16";
    const FrameFormat format = FrameFormat::parse(spec);
    FrameEncoder encoder(format);
    Bytes bytes;
    // 250 .. 255, 0 .. 9 (a wrap), then a reset to 0 after 9 (by 9 back, to 0) and 0 .. 4.
    std::vector<std::uint64_t> counters;
    for (std::uint64_t c = 250; c < 266; ++c) {
        counters.push_back(c % 256);
    }
    for (std::uint64_t c = 0; c < 5; ++c) {
        counters.push_back(c);
    }
    for (std::size_t k = 0; k < counters.size(); ++k) {
        const std::vector<double> rates{static_cast<double>(k), -static_cast<double>(k)};
        encoder.append({rates, counters[k], 0.0, 0.0}, bytes);
    }
    const Parsed parsed = parseAll(spec, bytes);
    EXPECT_EQ(parsed.stats.framesOk, counters.size());
    EXPECT_EQ(parsed.block.segmentStarts, std::vector<std::size_t>{16});
    EXPECT_EQ(parsed.block.sampleIndex[15], 15U);
    EXPECT_EQ(parsed.block.sampleIndex[16], 0U);
    EXPECT_EQ(parsed.stats.droppedSamples, 0U);
    EXPECT_EQ(parsed.stats.boardResets, 1U);
    expectChunkingIndependent(spec, bytes);
}

TEST(AsciiLines, ThirtyTwoBitCounterWraps) {
    const Parsed parsed =
        parseAll("ascii:gyros=1,counter", text("4294967294,1\n4294967295,2\n1,3\n"));
    EXPECT_EQ(parsed.block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 3}));
    EXPECT_EQ(parsed.stats.droppedSamples, 1U);
    EXPECT_EQ(parsed.stats.counterRestarts, 0U);
}

TEST(AsciiLines, GarbageBetweenLinesAndEveryChunking) {
    const std::string spec = "ascii:gyros=2,sep=comma,time";
    const Bytes stream = text("#?!\n0.01,1,2\r\ngarbage\n0.02,3,4\n\x01\x02\n0.03,5,6\n");
    const Parsed parsed = parseAll(spec, stream);
    EXPECT_EQ(parsed.stats.framesOk, 3U);
    EXPECT_EQ(parsed.stats.badFrames, 3U);
    EXPECT_EQ(parsed.block.deviceTimeS, (std::vector<double>{0.01, 0.02, 0.03}));
    EXPECT_EQ(parsed.block.ratesDpsValues, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    expectChunkingIndependent(spec, stream);
}

// --- parser state ---

TEST(FrameParserState, BlockOfAnotherGyroCountIsRejected) {
    FrameParser parser(FrameFormat::parse("ascii:gyros=2"));
    SampleBlock block;
    FrameParser(FrameFormat::parse("ascii:gyros=3")).feed(std::string_view("1,2,3\n"), block);
    ASSERT_EQ(block.sampleCount(), 1);
    EXPECT_THROW(parser.feed(std::string_view("1,2\n"), block), std::invalid_argument);
    block.clear();
    parser.feed(std::string_view("1,2\n"), block);
    EXPECT_EQ(block.gyroCount, 2);
    EXPECT_EQ(block.ratesDps().rows(), 2);
    EXPECT_EQ(block.ratesDps().cols(), 1);
}

TEST(FrameParserState, ResetForgetsCountersBufferAndStatistics) {
    FrameParser parser(FrameFormat::parse("ascii:gyros=1,counter"));
    SampleBlock block;
    parser.feed(std::string_view("5,1\nbad\n6,2\n7,"), block);
    EXPECT_EQ(parser.stats().badFrames, 1U);
    parser.reset();
    EXPECT_EQ(parser.stats().badFrames, 0U);
    EXPECT_EQ(parser.stats().bytesIn, 0U);
    EXPECT_TRUE(parser.lastProblem().empty());
    block.clear();
    parser.feed(std::string_view("100,3\n"), block);
    EXPECT_EQ(block.sampleIndex, std::vector<std::uint64_t>{0});
    EXPECT_EQ(parser.stats().droppedSamples, 0U);
    EXPECT_EQ(parser.stats().framesOk, 1U);
}

TEST(FrameParserState, BreakOffDropsTheCutLineAndForgetsContinuityButNotTheCounts) {
    FrameParser parser(FrameFormat::parse("ascii:gyros=1,counter,time"));
    SampleBlock block;
    // "7,0.07,12" was cut after "7,0.07,1": parsed, it would read 1 deg/s.
    parser.feed(std::string_view("5,0.05,10\n6,0.06,11\n7,0.07,1"), block);
    parser.breakOff();
    // The reopened stream: its counter jumps forward, its time goes back; neither is a
    // reset or a loss of the stream before, and the cut bytes join nothing.
    parser.feed(std::string_view("2,0.5,20\n3,0.51,21\n"), block);
    parser.finish(block);
    EXPECT_EQ(block.ratesDpsValues, (std::vector<double>{10, 11, 20, 21}));
    EXPECT_EQ(block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 0, 1}));
    EXPECT_TRUE(block.segmentStarts.empty());
    EXPECT_EQ(parser.stats().framesOk, 4U);
    EXPECT_EQ(parser.stats().badFrames, 0U);
    EXPECT_EQ(parser.stats().resyncBytesSkipped, std::string_view("7,0.07,1").size());
    EXPECT_EQ(parser.stats().droppedSamples, 0U);
    EXPECT_EQ(parser.stats().boardResets, 0U);
    EXPECT_EQ(parser.stats().bytesIn, 47U); // 28 + 19 bytes fed
    EXPECT_EQ(parser.lastProblem(), "byte 20: the stream broke off inside a frame (dropped)");
}

TEST(FrameParserState, DropIncompleteFrameKeepsTheContinuity) {
    FrameParser parser(FrameFormat::parse("ascii:gyros=1,counter"));
    SampleBlock block;
    // "7,12" cut after "7,1"; the same stream goes on at counter 9 (7 and 8 lost).
    parser.feed(std::string_view("5,10\n6,11\n7,1"), block);
    parser.dropIncompleteFrame();
    parser.feed(std::string_view("9,14\n"), block);
    EXPECT_EQ(block.ratesDpsValues, (std::vector<double>{10, 11, 14}));
    EXPECT_EQ(block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 4}));
    EXPECT_EQ(parser.stats().droppedSamples, 2U);
    EXPECT_EQ(parser.stats().resyncBytesSkipped, 3U);
    EXPECT_EQ(parser.stats().badFrames, 0U);
}

// --- encoder ---

TEST(FrameEncoder, WritesTheHandWrittenFrames) {
    const std::vector<double> rates = {10.0, -10.0};
    std::vector<std::uint8_t> out;
    FrameEncoder(FrameFormat::parse(kBigEndianCrcSpec)).append({rates, 258, 0.0, 0.0}, out);
    EXPECT_EQ(out, kBigEndianCrcFrame);
    out.clear();
    // The counter is written modulo 2^16: 65536 + 258.
    FrameEncoder(FrameFormat::parse(kLittleEndianCrcSpec)).append({rates, 65794, 0.0, 0.0}, out);
    EXPECT_EQ(out, kLittleEndianCrcFrame);
    out.clear();
    FrameEncoder(
        FrameFormat::parse("ascii:gyros=2,sep=semicolon,counter=8,time,reference,scale=0.5"))
        .append({rates, 300, 0.25, 1.5}, out);
    EXPECT_EQ(out, text("44;0.25;20;-20;3\n"));
    out.clear();
    FrameEncoderOptions threeDigits;
    threeDigits.significantDigits = 3;
    const std::vector<double> thirds = {1.0 / 3.0, -200.0 / 3.0};
    FrameEncoder(FrameFormat::parse("ascii:gyros=2,sep=space"), threeDigits).append({thirds}, out);
    EXPECT_EQ(out, text("0.333 -66.7\n"));
}

TEST(FrameEncoder, RejectsValuesThatDoNotFit) {
    const FrameEncoder int16(FrameFormat::parse("binary:gyros=1,type=int16,scale=0.01"));
    std::vector<std::uint8_t> out;
    const std::vector<double> fits = {327.67};
    const std::vector<double> tooLarge = {327.68};
    EXPECT_NO_THROW(int16.append({fits}, out));
    try {
        int16.append({tooLarge}, out);
        ADD_FAILURE() << "no range error";
    } catch (const std::range_error& error) {
        EXPECT_NE(std::string(error.what()).find("range -327.68 to 327.67 deg/s"),
                  std::string::npos)
            << error.what();
    }
    const std::vector<double> notFinite = {std::numeric_limits<double>::quiet_NaN()};
    EXPECT_THROW(int16.append({notFinite}, out), std::invalid_argument);
    const std::vector<double> twoRates = {1.0, 2.0};
    EXPECT_THROW(int16.append({twoRates}, out), std::invalid_argument);
    const FrameEncoder float32(FrameFormat::parse("binary:gyros=1,type=float32"));
    const std::vector<double> huge = {1e39};
    EXPECT_THROW(float32.append({huge}, out), std::range_error);
    EXPECT_THROW(FrameEncoder(FrameFormat::parse("ascii:gyros=1"), FrameEncoderOptions{18}),
                 std::invalid_argument);
}

// Encoded random samples parse back to the values the format can carry: exact doubles for
// shortest ASCII, float-rounded for float32, the nearest count times the scale for integers.
TEST(FrameEncoder, RoundTripsThroughTheParser) {
    const std::vector<std::string> specs = {
        "ascii:gyros=5,sep=tab,counter=16,time,reference,scale=1",
        "ascii:gyros=5,sep=space,scale=0.1",
        "binary:gyros=5,type=int16,order=le,sync=AA55,counter=16,reference,checksum=crc16,scale=0."
        "01",
        "binary:gyros=5,type=int32,order=be,sync=DEADBEEF,counter=8,checksum=sum8,scale=1e-06",
        "binary:gyros=5,type=float32,order=be,sync=A5,counter=32,reference,checksum=xor,scale=1",
    };
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> rate(-300.0, 300.0);
    constexpr int kSamples = 300;
    for (const std::string& spec : specs) {
        SCOPED_TRACE(spec);
        const FrameFormat format = FrameFormat::parse(spec);
        const FrameEncoder encoder(format);
        std::vector<double> expectedRates;
        std::vector<double> expectedReference;
        std::vector<std::uint8_t> bytes;
        const auto carried = [&](double valueDps) {
            if (format.encoding == FrameEncoding::Ascii) {
                return valueDps / format.scaleDpsPerUnit * format.scaleDpsPerUnit;
            }
            if (format.sampleType == SampleType::Float32) {
                return static_cast<double>(static_cast<float>(valueDps));
            }
            return std::round(valueDps / format.scaleDpsPerUnit) * format.scaleDpsPerUnit;
        };
        for (int k = 0; k < kSamples; ++k) {
            std::vector<double> rates(5);
            for (double& value : rates) {
                value = rate(random);
                expectedRates.push_back(carried(value));
            }
            const double reference = rate(random);
            expectedReference.push_back(carried(reference));
            encoder.append({rates, static_cast<std::uint64_t>(k) * 2, k * 0.001, reference}, bytes);
        }
        const Parsed parsed = parseAll(spec, bytes);
        EXPECT_EQ(parsed.stats.framesOk, static_cast<std::uint64_t>(kSamples));
        ASSERT_EQ(parsed.block.sampleCount(), kSamples);
        for (std::size_t i = 0; i < expectedRates.size(); ++i) {
            ASSERT_NEAR(parsed.block.ratesDpsValues[i], expectedRates[i], 1e-9 * 300) << i;
        }
        if (format.hasReference) {
            for (std::size_t k = 0; k < expectedReference.size(); ++k) {
                ASSERT_NEAR(parsed.block.referenceDps[k], expectedReference[k], 1e-9 * 300) << k;
            }
        }
        // Every second counter value: one dropped sample between frames (modulo 8 bits too).
        EXPECT_EQ(parsed.stats.droppedSamples,
                  format.hasCounter ? static_cast<std::uint64_t>(kSamples - 1) : 0U);
        EXPECT_EQ(parsed.stats.counterRestarts, 0U);
        if (format.hasTime) {
            EXPECT_EQ(parsed.block.deviceTimeS[7], 7 * 0.001);
        }
    }
}

} // namespace
} // namespace vgyro
