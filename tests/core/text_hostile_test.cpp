// Hostile text input: overlong lines, streams without line breaks, NUL bytes, UTF-16,
// classic Mac OS line ends, values that overflow the statistics and too many gyros. Each
// must end in a CsvError naming the file, the line and (where there is one) the column.

#include "core/io/csv_reader.hpp"
#include "core/io/noise_header.hpp"
#include "core/io/text_file.hpp"
#include "core/model/gyro_array.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

class HostileText : public testing::Test {
protected:
    std::string write(const std::string& bytes) {
        std::ofstream(path_, std::ios::binary) << bytes;
        return path_;
    }

    // "file:line:column: message" of reading the file, or "no error".
    static std::string errorOf(const std::string& path) {
        try {
            readCsvFile(path, {});
        } catch (const CsvError& error) {
            return error.what();
        }
        return "no error";
    }

    ~HostileText() override { fs::remove(path_); }

    std::string path_ = (fs::temp_directory_path() /
                         ("vgyro_hostile_" + std::to_string(::getpid()) + "_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv"))
                            .string();
};

const std::string kHeader = "t,g1,g2\n";

TEST_F(HostileText, TheLimitIsOneMebibyte) {
    EXPECT_EQ(kMaxLineBytes, 1048576u);
    EXPECT_NE(overlongLineMessage().find("1 MiB"), std::string::npos);
}

TEST_F(HostileText, AnUnendedLineOverTheLimitIsAnErrorAtItsLine) {
    const std::string path = write(kHeader + "0,1,2\n" + std::string(kMaxLineBytes + 1, '7'));
    EXPECT_EQ(errorOf(path), path + ":3: " + overlongLineMessage());
}

TEST_F(HostileText, AnEndedLineOverTheLimitIsAnErrorAtItsLine) {
    std::string text = kHeader;
    for (int k = 0; k < 20; ++k) {
        text += std::to_string(k) + ",1,2\n";
    }
    const std::string path = write(text + std::string(kMaxLineBytes + 1, '7') + "\n0,1,2\n");
    EXPECT_EQ(errorOf(path), path + ":22: " + overlongLineMessage());
}

TEST_F(HostileText, AHugeFirstLineIsAnErrorBeforeTheFileIsRead) {
    const std::string path = write(std::string(3 * kMaxLineBytes, 'x'));
    EXPECT_EQ(errorOf(path), path + ":1: " + overlongLineMessage());
}

TEST_F(HostileText, AStreamWithoutLineBreaksEndsAtTheLimit) {
    // /dev/zero is endless: only the line limit ends the read.
    EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero:1: " + overlongLineMessage());
}

TEST_F(HostileText, ANulByteIsNamedWithItsLineAndColumn) {
    const std::string path = write(kHeader + std::string("0,1\0,2\n", 7));
    EXPECT_EQ(errorOf(path), path + ":2:4: a NUL byte: binary data, not text");
}

TEST_F(HostileText, ANulByteAfterTheHeadIsShownEscaped) {
    std::string text = kHeader;
    for (int k = 0; k < 20; ++k) {
        text += std::to_string(k) + ",1,2\n";
    }
    try {
        CsvReadOptions options;
        options.fileBlockBytes = 64; // the head ends before the NUL
        readCsvFile(write(text + std::string("20,1\0,2\n", 8)), options);
        FAIL() << "no error";
    } catch (const CsvError& error) {
        EXPECT_EQ(error.line(), 22u);
        EXPECT_EQ(error.column(), 2u);
        EXPECT_EQ(error.message(), "expected a number, found '1\\x00'");
    }
}

std::string utf16le(const std::string& ascii) {
    std::string bytes;
    for (const char c : ascii) {
        bytes += {c, '\0'};
    }
    return bytes;
}

TEST_F(HostileText, Utf16WithOrWithoutAByteOrderMarkIsNamed) {
    const std::string text = kHeader + "0,1,2\n0.01,2,3\n";
    for (const std::string& bytes : {"\xFF\xFE" + utf16le(text), utf16le(text)}) {
        const std::string path = write(bytes);
        EXPECT_EQ(errorOf(path), path + ": UTF-16 text; save as UTF-8");
    }
}

TEST_F(HostileText, ClassicMacLineEndsAreRead) {
    const std::string text = "t,g1,g2\r0,1,2\r0.01,2,3\r0.02,1,2\r";
    for (const CsvReadResult& result :
         {readCsvFile(write(text), {}), parseCsv(text, "mac.csv", {})}) {
        ASSERT_EQ(result.recording.sampleCount(), 3);
        EXPECT_EQ(result.recording.timeS[2], 0.02);
        EXPECT_EQ(result.recording.ratesDps(1, 1), 3.0);
    }
    const std::string path = write("t,g1,g2\r0,1,2\r0.01,x,3\r");
    EXPECT_EQ(errorOf(path), path + ":3:2: expected a number, found 'x'");
}

TEST_F(HostileText, TheNoiseHeaderOfAClassicMacFileIsRead) {
    const HeaderParameters header =
        readHeaderParameters(write("# arw_deg_per_sqrt_h=6\r# rrw_deg_per_h_per_sqrt_h=100\r" +
                                   std::string("t,g1,g2\r0,1,2\r")));
    EXPECT_EQ(header.at(kArwHeaderKey), "6");
    EXPECT_EQ(header.at(kRrwHeaderKey), "100");
}

TEST_F(HostileText, AValueThatWouldOverflowTheStatisticsIsAnError) {
    const std::string path = write(kHeader + "0,1,2\n0.01,1e308,2\n");
    EXPECT_EQ(errorOf(path), path + ":3:2: number out of range (beyond +-1e100 the statistics "
                                    "overflow), found '1e308'");
}

TEST_F(HostileText, MoreGyroColumnsThanTheLimitStopBeforeTheData) {
    for (const int gyros : {kMaxGyroChannels, kMaxGyroChannels + 1, 1000}) {
        std::string header = "t";
        std::string row = "0";
        for (int i = 1; i <= gyros; ++i) {
            header += ",g" + std::to_string(i);
            row += ",1";
        }
        const std::string secondRow = "0.01" + row.substr(1);
        const std::string path = write(header + "\n" + row + "\n" + secondRow + "\n");
        EXPECT_EQ(errorOf(path),
                  gyros <= kMaxGyroChannels
                      ? "no error"
                      : path + ":1: at most 256 gyro channels, got " + std::to_string(gyros));
    }
}

TEST(GyroLimit, ArraysAndRecordingsStopAt256Gyros) {
    EXPECT_FALSE(gyroCountProblem(256));
    EXPECT_EQ(gyroCountProblem(257).value_or(""), "at most 256 gyro channels, got 257");
    EXPECT_TRUE(gyroCountProblem(1));
    const GyroNoise noise{1e-3, 0.0};
    EXPECT_NO_THROW(GyroArrayModel(std::vector<GyroNoise>(256, noise), 100.0));
    EXPECT_THROW(GyroArrayModel(std::vector<GyroNoise>(257, noise), 100.0), std::invalid_argument);
}

TEST(NoiseHeaderErrors, NameTheHeaderLine) {
    const HeaderParameters header = {
        {kArwHeaderKey, "6,abc"}, {kRrwHeaderKey, "1,2,3"}, {kCorrelationHeaderKey, "0.1,0.2"}};
    const auto message = [&](const auto& read) {
        try {
            read();
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message([&] { headerNumbersPerGyro(header, kArwHeaderKey, 2); }),
              "header line '# arw_deg_per_sqrt_h=6,abc': 'abc' is not a number");
    EXPECT_EQ(message([&] { headerNumbersPerGyro(header, kRrwHeaderKey, 2); }),
              "header line '# rrw_deg_per_h_per_sqrt_h=1,2,3' has 3 values, expected 1 or 2");
    EXPECT_EQ(message([&] { correlationFromHeader(header, 3); }),
              "header line '# arw_correlation=0.1,0.2' has 2 values, expected 3 for 3 gyros");
}

} // namespace
} // namespace vgyro
