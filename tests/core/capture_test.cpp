// Raw captures read through the live frame parser into a recording. The frames are made
// with FrameEncoder from known rates; the expected samples, gaps and counts follow from
// which bytes the test damages.

#include "core/io/csv_reader.hpp"
#include "core/stream/capture_reader.hpp"
#include "core/stream/frame_encoder.hpp"
#include "core/stream/stream_recorder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

constexpr int kSamples = 100;
constexpr double kFsHz = 50.0;

// Gyro i of sample k: k + 0.25 i deg/s (exact in int16 counts of 0.25 deg/s).
std::vector<std::uint8_t> captureBytes(const FrameFormat& format, std::vector<std::size_t>& ends) {
    const FrameEncoder encoder(format);
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < kSamples; ++k) {
        const std::array<double, 2> rates{k + 0.25, k + 0.5};
        encoder.append({rates, static_cast<std::uint64_t>(k), k / kFsHz, 7.0}, bytes);
        ends.push_back(bytes.size());
    }
    return bytes;
}

class Capture : public testing::Test {
protected:
    ~Capture() override { fs::remove(path_); }
    void write(const std::vector<std::uint8_t>& bytes) {
        std::ofstream(path_, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
    }
    std::string path_ =
        (fs::temp_directory_path() / ("vgyro_capture_" + std::to_string(::getpid()) + ".bin"))
            .string();
};

TEST_F(Capture, ADamagedFrameIsCountedAndLeavesAGap) {
    const FrameFormat format = FrameFormat::parse(
        "binary:gyros=2,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.25");
    std::vector<std::size_t> ends;
    std::vector<std::uint8_t> bytes = captureBytes(format, ends);
    bytes[ends[49] + 4] ^= 0xFF; // a gyro byte of frame 51 (sample 50): its CRC fails
    write(bytes);
    const CaptureReadResult result = readCapture(path_, format, kFsHz);
    EXPECT_EQ(result.stats.framesOk, 99u);
    EXPECT_EQ(result.stats.checksumFailures, 1u);
    EXPECT_EQ(result.stats.droppedSamples, 1u);
    const Recording& recording = result.recording;
    ASSERT_EQ(recording.sampleCount(), 99);
    EXPECT_EQ(recording.ratesDps(0, 49), 49.25);
    EXPECT_EQ(recording.ratesDps(1, 50), 51.5); // sample 51 follows sample 49
    EXPECT_EQ(recording.timeS[50], 51 / kFsHz); // the gap stays in the time axis
    EXPECT_EQ(recording.fsHz, kFsHz);
    EXPECT_FALSE(recording.referenceDps);
}

TEST_F(Capture, AsciiFramesWithTimeAndReference) {
    const FrameFormat format = FrameFormat::parse("ascii:gyros=2,counter,time,reference");
    std::vector<std::size_t> ends;
    write(captureBytes(format, ends));
    const CaptureReadResult result = readCapture(path_, format, std::nullopt);
    ASSERT_EQ(result.recording.sampleCount(), kSamples);
    EXPECT_NEAR(result.recording.fsHz, kFsHz, 1e-9);
    EXPECT_EQ(result.recording.timeS[10], 10 / kFsHz);
    EXPECT_EQ((*result.recording.referenceDps)[3], 7.0);
    EXPECT_EQ(describeParserStats(result.stats),
              "100 frames ok, 0 bad, 0 checksum failures, 0 overlong lines, 0 bytes skipped, 0 "
              "dropped samples, 0 counter restarts, 0 board resets");
}

TEST_F(Capture, NoGoodFrameOrNoTimeAxisIsAnError) {
    const FrameFormat format = FrameFormat::parse("binary:gyros=2,counter=16,checksum=crc16");
    write(std::vector<std::uint8_t>(300, 0xAA));
    EXPECT_THROW(readCapture(path_, format, kFsHz), CaptureError);
    std::vector<std::size_t> ends;
    write(captureBytes(format, ends));
    try {
        readCapture(path_, format, std::nullopt);
        FAIL() << "no error";
    } catch (const CaptureError& error) {
        EXPECT_EQ(std::string(error.what()),
                  path_ + ": the frames carry no time stamps: give the sample rate (fs)");
    }
}

TEST_F(Capture, ALongCaptureKeepsEverySampleInOrder) {
    // More samples than the reader's first ASCII storage (2^16) and than one 64 KiB read of
    // binary frames, so storage grows and frames are cut between reads; a ramp of known
    // rates (k / 4 and -k / 4 deg/s, exact in both encodings) and reference 7.
    constexpr int kLong = 150000;
    for (const char* spec : {"ascii:gyros=2,counter,reference",
                             "binary:gyros=2,type=int32,order=be,counter=32,checksum=crc16,"
                             "reference,scale=0.25"}) {
        const FrameFormat format = FrameFormat::parse(spec);
        const FrameEncoder encoder(format);
        std::vector<std::uint8_t> bytes;
        for (int k = 0; k < kLong; ++k) {
            const std::array<double, 2> rates{0.25 * k, -0.25 * k};
            encoder.append({rates, static_cast<std::uint64_t>(k), k / kFsHz, 7.0}, bytes);
        }
        write(bytes);
        const Recording recording = readCapture(path_, format, kFsHz).recording;
        ASSERT_EQ(recording.sampleCount(), kLong) << spec;
        bool inOrder = true;
        for (int k = 0; k < kLong; ++k) {
            inOrder = inOrder && recording.ratesDps(0, k) == 0.25 * k &&
                      recording.ratesDps(1, k) == -0.25 * k && recording.timeS[k] == k / kFsHz &&
                      (*recording.referenceDps)[k] == 7.0;
        }
        EXPECT_TRUE(inOrder) << spec;
    }
}

TEST(StreamRecorderSegments, ABoardResetIsMarkedInTheCsvBeforeTheNewSegment) {
    const fs::path folder =
        fs::temp_directory_path() / ("vgyro_segments_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::string csvPath;
    {
        // 16-bit counter with time: 65535 -> 0 is a wrap, then time and counter go back.
        FrameParser parser(FrameFormat::parse("ascii:gyros=1,counter=16,time"));
        SampleBlock block;
        parser.feed(std::string_view("65534,0.5,1\n65535,0.51,2\n0,0.52,3\n0,0,4\n1,0.01,5\n"),
                    block);
        ASSERT_EQ(block.segmentStarts, std::vector<std::size_t>{3});
        StreamRecorder recorder(folder.string(), {"test", "ascii:gyros=1,counter=16,time",
                                                  "device time", 0.0, 1, false});
        // Two appends, the reset in the second one's first sample: the marker still comes
        // with the first segment's last time.
        SampleBlock first = block;
        first.sampleIndex.resize(3);
        first.ratesDpsValues.resize(3);
        first.segmentStarts.clear();
        recorder.appendSamples(first, {0.5, 0.51, 0.52});
        SampleBlock second;
        second.gyroCount = 1;
        second.sampleIndex = {0, 1};
        second.ratesDpsValues = {4, 5};
        second.segmentStarts = {0};
        recorder.appendSamples(second, {0, 0.01});
        recorder.flush();
        EXPECT_EQ(recorder.segmentCount(), 2);
        EXPECT_EQ(recorder.segmentCauses(), std::vector<std::string>{"board reset at 0.52 s"});
        csvPath = recorder.csvPath();
    }
    std::ifstream in(csvPath);
    std::stringstream text;
    text << in.rdbuf();
    const std::string csv = text.str();
    const std::string data = csv.substr(csv.find("time_s,gyro1_dps\n"));
    EXPECT_EQ(data, "time_s,gyro1_dps\n0.5,1\n0.51,2\n0.52,3\n"
                    "# segment 2: board reset after time_s=0.52 s, the samples below start again\n"
                    "0,4\n0.01,5\n");
    fs::remove_all(folder);
}

TEST(StreamRecorderSegments, AReopenedPortStartsASegmentAndANewRawFile) {
    const fs::path folder =
        fs::temp_directory_path() / ("vgyro_reopened_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::string csvPath;
    std::vector<std::string> rawPaths;
    {
        StreamRecorder recorder(folder.string(),
                                {"test", "ascii:gyros=2", "arrival time", 0.0, 2, false});
        SampleBlock block;
        block.gyroCount = 2;
        block.sampleIndex = {0, 1};
        block.ratesDpsValues = {1, 2, 3, 4};
        recorder.appendRaw(std::vector<std::uint8_t>{'1', ',', '2', '\n', '3'});
        recorder.appendSamples(block, {0.1, 0.2});
        recorder.startSegmentAfterGap(2.5);
        block.ratesDpsValues = {5, 6, 7, 8};
        recorder.appendRaw(std::vector<std::uint8_t>{'5', ',', '6', '\n'});
        recorder.appendSamples(block, {2.8, 2.9});
        recorder.flush();
        EXPECT_EQ(recorder.segmentCount(), 2);
        EXPECT_EQ(recorder.segmentCauses(),
                  std::vector<std::string>{"port reopened after a gap of 2.5 s"});
        csvPath = recorder.csvPath();
        rawPaths = recorder.rawPaths();
    }
    const auto contents = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    };
    // Each connection's bytes in their own file: the cut "3" is not followed by "5,6".
    ASSERT_EQ(rawPaths.size(), 2U);
    EXPECT_EQ(rawPaths[1], rawPaths[0].substr(0, rawPaths[0].size() - 4) + "-reopened-1.bin");
    EXPECT_EQ(contents(rawPaths[0]), "1,2\n3");
    EXPECT_EQ(contents(rawPaths[1]), "5,6\n");
    const std::string csv = contents(csvPath);
    EXPECT_EQ(csv.substr(csv.find("time_s,")),
              "time_s,gyro1_dps,gyro2_dps\n0.1,1,2\n0.2,3,4\n"
              "# segment 2: port reopened after a gap of 2.5 s, the samples below do not "
              "continue the ones above\n2.8,5,6\n2.9,7,8\n");
    // The CSV reader takes it for a segment like a board reset's.
    CsvReadOptions options;
    options.segment = 2;
    const CsvReadResult second = readCsvFile(csvPath, options);
    EXPECT_EQ(second.recording.sampleCount(), 2);
    EXPECT_EQ(second.recording.ratesDps(0, 1), 7.0);
    for (const std::string& path : rawPaths) {
        fs::remove(path);
    }
    fs::remove_all(folder);
}

} // namespace
} // namespace vgyro
