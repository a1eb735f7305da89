// Tests of core/io: atomic files, report tables, the CSV reader and writer.

#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/noise_header.hpp"
#include "core/io/segment_marker.hpp"
#include "core/io/table.hpp"
#include "core/io/text_format.hpp"
#include "core/model/huge_pages.hpp"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A fresh directory per test, removed afterwards.
class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
                ("vgyro_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(path_)) {
            names.push_back(entry.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    fs::path path_;
};

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

CsvReadOptions withFs(double fsHz) {
    CsvReadOptions options;
    options.fsHz = fsHz;
    return options;
}

// Runs parse and checks that it throws a CsvError at the given place with the given text.
template <typename Parse>
void expectCsvError(Parse parse, std::size_t line, std::size_t column, const std::string& what) {
    try {
        parse();
        FAIL() << "no CsvError, expected: " << what;
    } catch (const CsvError& error) {
        EXPECT_EQ(error.line(), line) << error.what();
        EXPECT_EQ(error.column(), column) << error.what();
        EXPECT_EQ(std::string(error.what()), what);
    }
}

std::uint64_t bitsOf(double value) {
    return std::bit_cast<std::uint64_t>(value);
}

// ---------------------------------------------------------------------------- round trip

// Values that stress shortest round-trip formatting: ordinary rates, tiny, huge, negative,
// subnormal and negative zero.
double stressValue(std::mt19937_64& random, std::size_t k) {
    std::normal_distribution<double> normal(0.0, 1.0);
    switch (k % 6) {
    case 0:
        return 40.0 + normal(random);
    case 1:
        return normal(random) * 1e-300;
    case 2: // recordings stop at kMaxValueMagnitude = 1e100
        return normal(random) * 1e99;
    case 3:
        return -std::exp(20.0 * normal(random));
    case 4:
        return std::numeric_limits<double>::denorm_min() * static_cast<double>(random() % 1000);
    default:
        return -0.0;
    }
}

TEST(CsvRoundTrip, WriterOutputReadsBackBitExactly) {
    TempDir dir;
    std::mt19937_64 random(12345);
    Recording original;
    original.fsHz = 123.456;
    constexpr Eigen::Index kSamples = 600;
    original.timeS = Recording::uniformTimeS(kSamples, original.fsHz);
    original.ratesDps.resize(4, kSamples);
    std::size_t n = 0;
    for (Eigen::Index k = 0; k < kSamples; ++k) {
        for (Eigen::Index i = 0; i < 4; ++i) {
            original.ratesDps(i, k) = stressValue(random, n++);
        }
    }
    original.referenceDps = Eigen::VectorXd(kSamples);
    for (Eigen::Index k = 0; k < kSamples; ++k) {
        (*original.referenceDps)[k] = stressValue(random, n++);
    }
    original.channelNames = {"x1", "x2", "gyro, \"odd\"", "x4"};
    original.provenance = "sim: seed=12345";
    const std::string path = dir.file("rec.csv");
    writeRecordingCsv(path, original, {"note: round trip"});

    const CsvReadResult result = readCsvFile(path, {});
    const Recording& read = result.recording;
    EXPECT_EQ(bitsOf(read.fsHz), bitsOf(original.fsHz));
    EXPECT_FALSE(result.report.fsEstimated);
    EXPECT_EQ(read.channelNames, original.channelNames);
    EXPECT_EQ(read.provenance, "csv:" + path);
    ASSERT_EQ(read.ratesDps.rows(), 4);
    ASSERT_EQ(read.sampleCount(), kSamples);
    ASSERT_TRUE(read.referenceDps.has_value());
    for (Eigen::Index k = 0; k < kSamples; ++k) {
        EXPECT_EQ(bitsOf(read.timeS[k]), bitsOf(original.timeS[k])) << "sample " << k;
        EXPECT_EQ(bitsOf((*read.referenceDps)[k]), bitsOf((*original.referenceDps)[k]));
        for (Eigen::Index i = 0; i < 4; ++i) {
            EXPECT_EQ(bitsOf(read.ratesDps(i, k)), bitsOf(original.ratesDps(i, k)))
                << "gyro " << i << " sample " << k;
        }
    }
}

TEST(CsvWriter, WritesCommentsHeaderAndShortestNumbers) {
    TempDir dir;
    Recording recording;
    recording.fsHz = 200.0;
    recording.timeS = Recording::uniformTimeS(2, 200.0);
    recording.ratesDps.resize(2, 2);
    recording.ratesDps << 40.123456789, 0.1, -1.5, 1e-7;
    recording.provenance = "test";
    const std::string path = dir.file("out.csv");
    writeRecordingCsv(path, recording, {"operator: me"});
    EXPECT_EQ(readText(path), "# provenance: test\n"
                              "# fs_hz=200\n"
                              "# operator: me\n"
                              "time_s,gyro1_dps,gyro2_dps\n"
                              "0,40.123456789,-1.5\n"
                              "0.005,0.1,1e-07\n");
}

TEST(CsvWriter, GenericColumnsShareTheFormat) {
    const Eigen::VectorXd time = Eigen::Vector2d(0.0, 0.5);
    const Eigen::VectorXd fused = Eigen::Vector2d(25.25, -3.0);
    std::ostringstream out;
    writeColumnsCsv(out, {"fused"}, {CsvColumn("time_s", time), CsvColumn("direct_dps", fused)});
    EXPECT_EQ(out.str(), "# fused\ntime_s,direct_dps\n0,25.25\n0.5,-3\n");
}

TEST(CsvWriter, RejectsBadColumnsWithoutTouchingTheTarget) {
    TempDir dir;
    const std::string path = dir.file("out.csv");
    writeText(path, "old\n");
    const Eigen::VectorXd good = Eigen::Vector2d(1.0, 2.0);
    const Eigen::VectorXd withNaN = Eigen::Vector2d(1.0, kNaN);
    const Eigen::VectorXd shorter = Eigen::VectorXd::Ones(1);
    EXPECT_THROW(writeColumnsCsv(path, {}, {CsvColumn("a", good), CsvColumn("b", withNaN)}),
                 std::invalid_argument);
    EXPECT_THROW(writeColumnsCsv(path, {}, {CsvColumn("a", good), CsvColumn("b", shorter)}),
                 std::invalid_argument);
    EXPECT_THROW(writeColumnsCsv(path, {"two\nlines"}, {CsvColumn("a", good)}),
                 std::invalid_argument);
    EXPECT_EQ(readText(path), "old\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
}

TEST(CsvWriter, RefusesChannelNamesThatWouldReadBackAsTimeOrReference) {
    TempDir dir;
    Recording recording;
    recording.fsHz = 10.0;
    recording.timeS = Recording::uniformTimeS(1, 10.0);
    recording.ratesDps = Eigen::MatrixXd::Zero(2, 1);
    recording.channelNames = {"gyro1", "reference"};
    EXPECT_THROW(writeRecordingCsv(dir.file("out.csv"), recording, {}), std::invalid_argument);
    EXPECT_TRUE(dir.entries().empty());
}

// ----------------------------------------------------------------------- layout detection

struct DelimiterCase {
    const char* separator;
    Delimiter expected;
};

class CsvDelimiterTest : public ::testing::TestWithParam<DelimiterCase> {};

TEST_P(CsvDelimiterTest, DetectsDelimiterWithHeader) {
    const std::string s = GetParam().separator;
    const std::string text = "time_s" + s + "a" + s + "b\n" +  //
                             "0" + s + "1.5" + s + "-2.25\n" + //
                             "0.5" + s + "3.125" + s + "4\n";
    const CsvReadResult result = parseCsv(text, "mem", {});
    EXPECT_EQ(result.report.delimiter, GetParam().expected);
    EXPECT_TRUE(result.report.hasHeader);
    EXPECT_EQ(result.report.timeColumn, std::optional<std::size_t>(1));
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 1.5, 3.125, -2.25, 4.0).finished());
    EXPECT_EQ(result.recording.timeS, Eigen::Vector2d(0.0, 0.5));
    EXPECT_EQ(result.recording.fsHz, 2.0);
}

TEST_P(CsvDelimiterTest, DetectsDelimiterWithoutHeader) {
    const std::string s = GetParam().separator;
    const std::string text = "1.5" + s + "-2.25" + s + "7\n" + "3.125" + s + "4" + s + "8\n";
    const CsvReadResult result = parseCsv(text, "mem", withFs(100.0));
    EXPECT_EQ(result.report.delimiter, GetParam().expected);
    EXPECT_FALSE(result.report.hasHeader);
    EXPECT_FALSE(result.report.timeColumn.has_value());
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"gyro1", "gyro2", "gyro3"}));
    const Eigen::MatrixXd expected =
        (Eigen::Matrix<double, 3, 2>() << 1.5, 3.125, -2.25, 4.0, 7.0, 8.0).finished();
    EXPECT_EQ(result.recording.ratesDps, expected);
    EXPECT_EQ(result.recording.timeS, Eigen::Vector2d(0.0, 0.01));
}

INSTANTIATE_TEST_SUITE_P(Separators, CsvDelimiterTest,
                         ::testing::Values(DelimiterCase{",", Delimiter::Comma},
                                           DelimiterCase{";", Delimiter::Semicolon},
                                           DelimiterCase{"\t", Delimiter::Tab},
                                           DelimiterCase{"   ", Delimiter::Whitespace},
                                           DelimiterCase{" \t ", Delimiter::Tab}));

// A log's evenly spaced stamps are kept as the rule t_k = k / fs (8 bytes a sample less), with
// the bits the text parses to; a log with a dropped line keeps its stamps.
TEST(CsvReader, EvenStampsAreKeptAsTheRuleWithTheParsedBits) {
    std::string even = "time_s,a,b\n";
    std::string dropped = even;
    std::vector<double> parsedS;
    for (int k = 0; k < 400; ++k) {
        const std::string stamp = std::to_string(k / 100) + "." + (k % 100 < 10 ? "0" : "") +
                                  std::to_string(k % 100); // k / 100 Hz as text
        const std::string line = stamp + "," + std::to_string(k) + ",1\n";
        even += line;
        dropped += k == 123 ? "" : line;
        parsedS.push_back(std::stod(stamp));
    }
    const CsvReadResult evenRead = parseCsv(even, "mem", {});
    EXPECT_TRUE(evenRead.recording.timeS.isUniform());
    EXPECT_NEAR(evenRead.recording.fsHz, 100.0, 1e-9); // 1 / the median step: ulps off 100
    const Eigen::Map<const Eigen::VectorXd> expectedS(parsedS.data(), 400);
    EXPECT_EQ(evenRead.recording.timeS.values(), expectedS);

    const CsvReadResult droppedRead = parseCsv(dropped, "mem", {});
    EXPECT_FALSE(droppedRead.recording.timeS.isUniform());
    ASSERT_EQ(droppedRead.recording.sampleCount(), 399);
    EXPECT_EQ(droppedRead.recording.timeS(122), parsedS[122]);
    EXPECT_EQ(droppedRead.recording.timeS(123), parsedS[124]);
}

TEST(CsvReader, SemicolonWinsOverDecimalCommas) {
    // A European export: ';' separates fields, ',' would be the decimal separator.
    expectCsvError([] { parseCsv("a;b\n1,5;2,5\n", "mem", withFs(1.0)); }, 2, 1,
                   "mem:2:1: expected a number, found '1,5'");
}

TEST(CsvReader, PaddedFieldsCrlfAndByteOrderMark) {
    const std::string text = "\xEF\xBB\xBFt, g1 ,g2\r\n0, 1 ,+2\r\n0.25 ,3, 4\r\n";
    const CsvReadResult result = parseCsv(text, "mem", {});
    EXPECT_EQ(result.report.columnNames, (std::vector<std::string>{"t", "g1", "g2"}));
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 1, 3, 2, 4).finished());
    EXPECT_EQ(result.recording.fsHz, 4.0);
}

TEST(CsvReader, QuotedHeaderNames) {
    const std::string text = "\"time, s\",\"gyro \"\"A\"\"\",gyro_b_dps\n0,1,2\n1,3,4\n";
    const CsvReadResult result = parseCsv(text, "mem", {});
    EXPECT_EQ(result.report.columnNames,
              (std::vector<std::string>{"time, s", "gyro \"A\"", "gyro_b_dps"}));
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"gyro \"A\"", "gyro_b"}));
}

TEST(CsvReader, HeaderForcedOffReportsTheHeaderAsBadData) {
    CsvReadOptions options = withFs(1.0);
    options.hasHeader = false;
    expectCsvError([&] { parseCsv("a,b\n1,2\n", "mem", options); }, 1, 1,
                   "mem:1:1: expected a number, found 'a'");
}

TEST(CsvReader, NanInTheFirstLineIsDataNotAHeader) {
    expectCsvError([] { parseCsv("1,nan\n1,2\n", "mem", withFs(1.0)); }, 1, 2,
                   "mem:1:2: expected a finite number, found 'nan'");
}

// ------------------------------------------------------------------------------ comments

TEST(CsvReader, SkipsCommentsAndBlankLinesAnywhere) {
    const std::string text = "# recorded on the turntable\n"
                             "\n"
                             "time_s,a,b\n"
                             "  # a comment after blanks\n"
                             "0,1,2\n"
                             "\n"
                             "# between data lines\n"
                             "0.1,3,4\n";
    const CsvReadResult result = parseCsv(text, "mem", {});
    EXPECT_EQ(result.report.dataLines, 2U);
    EXPECT_EQ(result.report.skippedLines, 0U);
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 1, 3, 2, 4).finished());
}

TEST(CsvReader, CustomCommentPrefix) {
    CsvReadOptions options = withFs(1.0);
    options.commentPrefix = "//";
    const CsvReadResult result = parseCsv("// note\n1 2\n// # note\n3 4\n", "mem", options);
    EXPECT_EQ(result.report.dataLines, 2U);
}

TEST(CsvReader, FsCommentSuppliesTheSampleRate) {
    const CsvReadResult result = parseCsv("# fs_hz = 250\na,b\n1,2\n3,4\n", "mem", {});
    EXPECT_EQ(result.recording.fsHz, 250.0);
    EXPECT_FALSE(result.report.fsEstimated);
    EXPECT_EQ(result.recording.timeS, Eigen::Vector2d(0.0, 1.0 / 250.0));
}

TEST(CsvReader, OptionFsOverridesTheComment) {
    const CsvReadResult result = parseCsv("# fs_hz=250\n1,2\n3,4\n", "mem", withFs(100.0));
    EXPECT_EQ(result.recording.fsHz, 100.0);
}

TEST(CsvReader, BadOrConflictingFsComments) {
    expectCsvError([] { parseCsv("# fs_hz=abc\n1,2\n", "mem", {}); }, 1, 0,
                   "mem:1: invalid sample rate in comment, found 'abc'");
    expectCsvError([] { parseCsv("# fs_hz=-5\n1,2\n", "mem", {}); }, 1, 0,
                   "mem:1: invalid sample rate in comment, found '-5'");
    expectCsvError([] { parseCsv("# fs_hz=100\n# fs_hz=200\n1,2\n", "mem", {}); }, 2, 0,
                   "mem:2: conflicting sample rates in comments: 100 and 200 Hz");
}

// -------------------------------------------------------------------------------- columns

const std::string kFiveColumns = "time_s,g1,g2,g3,true_rate\n"
                                 "0,1,2,3,10\n"
                                 "0.5,4,5,6,20\n";

TEST(CsvReader, DetectsTimeAndReferenceColumnsByName) {
    const CsvReadResult result = parseCsv(kFiveColumns, "mem", {});
    EXPECT_EQ(result.report.timeColumn, std::optional<std::size_t>(1));
    EXPECT_EQ(result.report.referenceColumn, std::optional<std::size_t>(5));
    EXPECT_EQ(result.report.gyroColumns, (std::vector<std::size_t>{2, 3, 4}));
    ASSERT_TRUE(result.recording.referenceDps.has_value());
    EXPECT_EQ(*result.recording.referenceDps, Eigen::Vector2d(10.0, 20.0));
}

TEST(CsvReader, SelectsColumnsByNameAndIndexInTheGivenOrder) {
    CsvReadOptions options;
    options.gyroColumns = {ColumnRef::byName("g3"), ColumnRef::byIndex(2)};
    options.referenceColumn = NoColumn{};
    const CsvReadResult result = parseCsv(kFiveColumns, "mem", options);
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"g3", "g1"}));
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 3, 6, 1, 4).finished());
    EXPECT_FALSE(result.recording.referenceDps.has_value());
}

TEST(CsvReader, ExplicitTimeAndReferenceColumns) {
    CsvReadOptions options;
    options.timeColumn = ColumnRef::byIndex(5);
    options.referenceColumn = ColumnRef::byName("g1");
    const std::string text = "a,g1,b,c,stamp\n1,2,3,4,0\n5,6,7,8,0.25\n";
    const CsvReadResult result = parseCsv(text, "mem", options);
    EXPECT_EQ(result.recording.timeS, Eigen::Vector2d(0.0, 0.25));
    EXPECT_EQ(*result.recording.referenceDps, Eigen::Vector2d(2.0, 6.0));
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(CsvReader, NoTimeColumnTurnsATimeNamedColumnIntoAGyro) {
    CsvReadOptions options = withFs(10.0);
    options.timeColumn = NoColumn{};
    const CsvReadResult result = parseCsv("time_s,g\n0,1\n1,2\n", "mem", options);
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"time_s", "g"}));
}

TEST(CsvReader, UnselectedColumnsMayHoldText) {
    CsvReadOptions options = withFs(10.0);
    options.hasHeader = false;
    options.gyroColumns = {ColumnRef::byIndex(1), ColumnRef::byIndex(3)};
    const CsvReadResult result = parseCsv("1,ok,2\n3,fault,4\n", "mem", options);
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 1, 3, 2, 4).finished());
}

TEST(CsvReader, ColumnSelectionErrors) {
    const auto parseWith = [](CsvReadOptions options) {
        return [options] { parseCsv(kFiveColumns, "mem", options); };
    };
    CsvReadOptions unknown;
    unknown.gyroColumns = {ColumnRef::byName("g1"), ColumnRef::byName("gyro9")};
    expectCsvError(parseWith(unknown), 1, 0,
                   "mem:1: unknown column 'gyro9' (columns are: time_s, g1, g2, g3, true_rate)");
    CsvReadOptions outOfRange;
    outOfRange.referenceColumn = ColumnRef::byIndex(6);
    expectCsvError(parseWith(outOfRange), 1, 0,
                   "mem:1: column 6 out of range (the file has 5 columns)");
    CsvReadOptions twice;
    twice.gyroColumns = {ColumnRef::byName("g1"), ColumnRef::byIndex(2)};
    expectCsvError(parseWith(twice), 1, 0,
                   "mem:1: column 2 ('g1') is selected as gyro and as gyro");
    CsvReadOptions timeAsGyro;
    timeAsGyro.timeColumn = ColumnRef::byName("g1");
    timeAsGyro.gyroColumns = {ColumnRef::byName("g1"), ColumnRef::byName("g2")};
    expectCsvError(parseWith(timeAsGyro), 1, 0,
                   "mem:1: column 2 ('g1') is selected as time and as gyro");
    CsvReadOptions oneGyro;
    oneGyro.gyroColumns = {ColumnRef::byName("g2")};
    expectCsvError(parseWith(oneGyro), 1, 0, "mem:1: at least 2 gyro columns needed, found 1");
    EXPECT_THROW(ColumnRef::byIndex(0), std::invalid_argument);
    EXPECT_THROW(ColumnRef::byName(""), std::invalid_argument);
}

TEST(CsvReader, FewerThanTwoGyrosAfterTimeAndReference) {
    expectCsvError([] { parseCsv("# c\ntime,gyro,ref\n0,1,2\n1,2,3\n", "mem", {}); }, 2, 0,
                   "mem:2: at least 2 gyro columns needed, found 1");
}

TEST(CsvReader, NameWithoutHeaderAndAmbiguousDetection) {
    CsvReadOptions byName = withFs(1.0);
    byName.gyroColumns = {ColumnRef::byName("a"), ColumnRef::byName("b")};
    expectCsvError([&] { parseCsv("1,2\n", "mem", byName); }, 1, 0,
                   "mem:1: column 'a' given by name, but the file has no header line");
    expectCsvError([] { parseCsv("time_s,timestamp,a,b\n0,0,1,2\n", "mem", {}); }, 1, 0,
                   "mem:1: several time columns: column 1 ('time_s') and column 2 "
                   "('timestamp') (choose one in the options)");
}

TEST(CsvReader, TimeNameDetectionRules) {
    EXPECT_TRUE(looksLikeTimeColumn("time_s"));
    EXPECT_TRUE(looksLikeTimeColumn("Timestamp"));
    EXPECT_TRUE(looksLikeTimeColumn("t"));
    EXPECT_TRUE(looksLikeTimeColumn("t [s]"));
    EXPECT_FALSE(looksLikeTimeColumn("temperature"));
    EXPECT_FALSE(looksLikeTimeColumn("gyro_t"));
    EXPECT_TRUE(looksLikeReferenceColumn("Reference_dps"));
    EXPECT_TRUE(looksLikeReferenceColumn("true rate"));
    EXPECT_FALSE(looksLikeReferenceColumn("gyro_ref"));
}

// ---------------------------------------------------------------------- sample rate

TEST(CsvReader, EstimatesFsFromTheMedianStep) {
    // Steps 0.005, 0.005, 0.006, 0.005: median 0.005 s.
    const std::string text = "t,a,b\n0,1,1\n0.005,1,1\n0.01,1,1\n0.016,1,1\n0.021,1,1\n";
    const CsvReadResult result = parseCsv(text, "mem", {});
    EXPECT_TRUE(result.report.fsEstimated);
    EXPECT_NEAR(result.recording.fsHz, 200.0, 1e-9);
}

TEST(CsvReader, GivenFsIsUsedAndChecked) {
    const std::string text = "t,a,b\n0,1,1\n0.005,1,1\n0.01,1,1\n";
    const CsvReadResult result = parseCsv(text, "mem", withFs(200.0));
    EXPECT_FALSE(result.report.fsEstimated);
    EXPECT_EQ(result.recording.fsHz, 200.0);
    expectCsvError([&] { parseCsv(text, "mem", withFs(250.0)); }, 0, 0,
                   "mem: the time stamps' median step of 0.005 s (200 Hz) disagrees with the "
                   "sample rate of 250 Hz");
    expectCsvError([&] { parseCsv(text, "mem", withFs(-1.0)); }, 0, 0,
                   "mem: sample rate must be > 0 Hz, got -1");
}

TEST(CsvReader, NoTimeColumnAndNoFs) {
    expectCsvError([] { parseCsv("a,b\n1,2\n", "mem", {}); }, 0, 0,
                   "mem: no time column and no sample rate given (use fs)");
}

TEST(CsvReader, OneTimeStampCannotGiveFs) {
    expectCsvError([] { parseCsv("t,a,b\n0,1,2\n", "mem", {}); }, 0, 0,
                   "mem: at least 2 samples needed to estimate the sample rate (use fs)");
}

TEST(CsvReader, EmptyInput) {
    expectCsvError([] { parseCsv("# only a comment\n\n", "mem", withFs(1.0)); }, 0, 0,
                   "mem: no data lines");
    expectCsvError([] { parseCsv("a,b\n", "mem", withFs(1.0)); }, 0, 0, "mem: no data lines");
}

// --------------------------------------------------------------------- scale and offset

TEST(CsvReader, AppliesScaleAndOffsetPerChannel) {
    CsvReadOptions options = withFs(1.0);
    options.scale = {0.5, -2.0};
    options.offset = {1.0, 0.25};
    const CsvReadResult result = parseCsv("10,3\n-4,0.5\n", "mem", options);
    const Eigen::Matrix2d expected =
        (Eigen::Matrix2d() << 10 * 0.5 + 1.0, -4 * 0.5 + 1.0, 3 * -2.0 + 0.25, 0.5 * -2.0 + 0.25)
            .finished();
    EXPECT_EQ(result.recording.ratesDps, expected);
}

TEST(CsvReader, OneScaleValueServesEveryChannel) {
    CsvReadOptions options = withFs(1.0);
    options.scale = {0.25};
    options.offset = {-1.0};
    const CsvReadResult result = parseCsv("8,-4,2\n", "mem", options);
    EXPECT_EQ(result.recording.ratesDps,
              (Eigen::Vector3d() << 8 * 0.25 - 1.0, -4 * 0.25 - 1.0, 2 * 0.25 - 1.0).finished());
}

TEST(CsvReader, ScaleOfTheWrongSize) {
    CsvReadOptions options = withFs(1.0);
    options.scale = {1.0, 2.0, 3.0};
    expectCsvError([&] { parseCsv("1,2\n", "mem", options); }, 0, 0,
                   "mem: 3 scale values given for 2 gyro channels");
}

// ---------------------------------------------------------------------------- bad fields

TEST(CsvReader, BadFieldsCarryLineAndColumn) {
    const std::string header = "# comment\ntime_s,a,b,c\n0,1,2,3\n";
    const auto parse = [&](const std::string& badLine) {
        return [text = header + badLine + "\n"] { parseCsv(text, "f.csv", {}); };
    };
    expectCsvError(parse("0.1,1,abc,3"), 4, 3, "f.csv:4:3: expected a number, found 'abc'");
    expectCsvError(parse("0.1,1,2.5x,3"), 4, 3, "f.csv:4:3: expected a number, found '2.5x'");
    expectCsvError(parse("0.1,1,,3"), 4, 3, "f.csv:4:3: expected a number, found an empty field");
    expectCsvError(parse("0.1,1,2"), 4, 4, "f.csv:4:4: expected 4 fields, found 3");
    expectCsvError(parse("0.1,1,2,3,4,5"), 4, 5, "f.csv:4:5: expected 4 fields, found 6");
    expectCsvError(parse("0.1,1,2,3,"), 4, 5, "f.csv:4:5: expected 4 fields, found 5");
    expectCsvError(parse("0.1,nan,2,3"), 4, 2, "f.csv:4:2: expected a finite number, found 'nan'");
    expectCsvError(parse("0.1,1,-inf,3"), 4, 3,
                   "f.csv:4:3: expected a finite number, found '-inf'");
    expectCsvError(parse("0.1,1,2,1e999"), 4, 4,
                   "f.csv:4:4: number out of range (beyond +-1e100 the statistics "
                   "overflow), found '1e999'");
    expectCsvError(parse("0.1,1,2,+-3"), 4, 4, "f.csv:4:4: expected a number, found '+-3'");
}

TEST(CsvReader, WhitespaceSeparatedFieldCounts) {
    const std::string header = "t a b\n0 1 2\n";
    expectCsvError([&] { parseCsv(header + "  1   2\n", "w", {}); }, 3, 3,
                   "w:3:3: expected 3 fields, found 2");
    expectCsvError([&] { parseCsv(header + "1 2 3 4 5 \n", "w", {}); }, 3, 4,
                   "w:3:4: expected 3 fields, found 5");
}

TEST(CsvReader, DecreasingTimeIsAnError) {
    const std::string text = "g1,g2,time_s\n1,2,0\n1,2,0.02\n1,2,0.01\n";
    expectCsvError([&] { parseCsv(text, "mem", {}); }, 4, 3,
                   "mem:4:3: time stamps not increasing: 0.01 s after 0.02 s at line 3");
}

TEST(CsvReader, SkipPolicyCountsAndReportsBadLines) {
    std::string text = "a,b\n";
    std::vector<std::size_t> expectedFirst;
    for (int k = 0; k < 30; ++k) {
        const bool bad = k % 2 == 1;
        text += bad ? "1,x\n" : std::to_string(k) + ",1\n";
        if (bad && expectedFirst.size() < kMaxReportedSkippedLines) {
            expectedFirst.push_back(static_cast<std::size_t>(k) + 2); // line 1 is the header
        }
    }
    CsvReadOptions options = withFs(1.0);
    options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    const CsvReadResult result = parseCsv(text, "mem", options);
    EXPECT_EQ(result.report.skippedLines, 15U);
    EXPECT_EQ(result.report.dataLines, 15U);
    EXPECT_EQ(result.report.firstSkippedLineNumbers, expectedFirst);
    for (Eigen::Index k = 0; k < 15; ++k) {
        EXPECT_EQ(result.recording.ratesDps(0, k), static_cast<double>(2 * k));
    }
}

TEST(CsvReader, SkipPolicyDropsNanAndShortLines) {
    CsvReadOptions options = withFs(1.0);
    options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    const CsvReadResult result = parseCsv("1,2\nnan,2\n3\n4,5\n1,inf\n", "mem", options);
    EXPECT_EQ(result.report.firstSkippedLineNumbers, (std::vector<std::size_t>{2, 3, 5}));
    EXPECT_EQ(result.recording.ratesDps, (Eigen::Matrix2d() << 1, 4, 2, 5).finished());
}

TEST(CsvReader, AllLinesBad) {
    CsvReadOptions options = withFs(1.0);
    options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    expectCsvError([&] { parseCsv("a,b\n1,x\n", "mem", options); }, 0, 0,
                   "mem: no data lines (bad lines skipped: 1)");
}

// --------------------------------------------------------------------------- time stamps

TEST(CsvReader, CountsGapsJitterAndNonMonotonicSteps) {
    // Steps: 0.01, 0.01, 0.0101, 0.0099, 0.03 (gap), 0.01, 0 (not increasing), 0.0099,
    // 0.016 (gap: just over 1.5 T), 0.0149 (not a gap: just under).
    const std::vector<double> times = {0.0,  0.01, 0.02,   0.0301, 0.04,  0.07,
                                       0.08, 0.08, 0.0899, 0.1059, 0.1208};
    std::string text = "t,a,b\n";
    for (const double t : times) {
        std::ostringstream line;
        line.precision(17);
        line << t << ",1,2\n";
        text += line.str();
    }
    CsvReadOptions options = withFs(100.0);
    options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    const CsvReadResult result = parseCsv(text, "mem", options);
    double expectedJitterS = 0.0;
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const double stepS = times[k + 1] - times[k];
        if (stepS > 0.0 && stepS < 0.015) {
            expectedJitterS = std::max(expectedJitterS, std::abs(stepS - 0.01));
        }
    }
    EXPECT_EQ(result.report.timeGaps, 2U);
    EXPECT_EQ(result.report.nonMonotonicSteps, 1U);
    EXPECT_EQ(result.report.maxTimeJitterS, expectedJitterS);
    EXPECT_NEAR(expectedJitterS, 0.0049, 1e-12); // from the 0.0149 s step
    EXPECT_EQ(result.report.dataLines, times.size());
}

TEST(CsvReader, RepeatedTimeStampIsAnErrorUnderFail) {
    expectCsvError([] { parseCsv("t,a,b\n0,1,2\n0,1,2\n", "mem", {}); }, 3, 1,
                   "mem:3:1: time stamps not increasing: 0 s after 0 s at line 2");
}

// ------------------------------------------------------------------------------ progress

std::string manyLines(std::size_t lines) {
    std::string text;
    for (std::size_t k = 0; k < lines; ++k) {
        text += "0.123456789,1.23456789,-2.3456789\n";
    }
    return text;
}

TEST(CsvReader, ReportsProgressUpToTheTotal) {
    const std::string text = manyLines(400000); // about 14 MB: several progress steps
    std::vector<std::size_t> done;
    CsvReadOptions options = withFs(1.0);
    options.progress = [&](std::size_t bytesDone, std::size_t bytesTotal) {
        EXPECT_EQ(bytesTotal, text.size());
        done.push_back(bytesDone);
        return true;
    };
    const CsvReadResult result = parseCsv(text, "mem", options);
    EXPECT_EQ(result.report.dataLines, 400000U);
    ASSERT_GE(done.size(), 3U);
    EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
    EXPECT_EQ(done.back(), text.size());
}

TEST(CsvReader, CancellingThrowsCsvCancelled) {
    const std::string text = manyLines(400000);
    int calls = 0;
    CsvReadOptions options = withFs(1.0);
    options.progress = [&](std::size_t, std::size_t) { return ++calls < 2; };
    EXPECT_THROW(parseCsv(text, "mem", options), CsvCancelled);
    EXPECT_EQ(calls, 2);
}

TEST(CsvReader, GarbageGivesCsvErrorsOrRecordingsNeverAnythingElse) {
    // Anything else escaping (std::invalid_argument from Recording::validate, a crash under
    // the sanitizers) would be a reader bug.
    constexpr std::string_view kAlphabet = "0123456789.,;\t \n\r-+eE#naif\"x";
    std::mt19937_64 random(7);
    std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
    std::uniform_int_distribution<std::size_t> length(0, 60);
    std::size_t parsed = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        std::string text;
        for (std::size_t n = length(random); n > 0; --n) {
            text += kAlphabet[pick(random)];
        }
        CsvReadOptions options;
        if (trial % 2 == 0) {
            options.fsHz = 10.0;
        }
        if (trial % 3 == 0) {
            options.badLines = CsvReadOptions::BadLinePolicy::Skip;
        }
        try {
            const CsvReadResult result = parseCsv(text, "fuzz", options);
            EXPECT_GE(result.recording.gyroCount(), 2);
            EXPECT_TRUE(result.recording.ratesDps.allFinite());
            ++parsed;
        } catch (const CsvError&) {
        }
    }
    EXPECT_GT(parsed, 0U); // some inputs are valid, so the loop does reach the success path
}

// ---------------------------------------------------------------------------------- files

TEST(CsvReader, ReadsFilesAndReportsMissingOnes) {
    TempDir dir;
    const std::string path = dir.file("in.csv");
    writeText(path, "a b\n1 2\n");
    const CsvReadResult result = readCsvFile(path, withFs(5.0));
    EXPECT_EQ(result.recording.provenance, "csv:" + path);
    EXPECT_EQ(result.recording.fsHz, 5.0);
    const std::string missing = dir.file("missing.csv");
    expectCsvError([&] { readCsvFile(missing, {}); }, 0, 0,
                   missing + ": cannot open: No such file or directory");
}

// A file with everything that must survive being cut into blocks: a byte order mark,
// comments and blank lines among the data, CRLF line ends, a line longer than the small
// blocks below, a bad line and no line break at the end.
std::string awkwardFileText() {
    std::string text = "\xEF\xBB\xBF# fs_hz=100\r\ntime_s;gyro_a;gyro_b;ref_dps\r\n";
    for (int k = 0; k < 300; ++k) {
        const double timeS = k / 100.0;
        text += std::to_string(timeS) + ";" + std::to_string(k % 17 - 8.5) + ";" +
                std::to_string(0.125 * k) + ";" + std::to_string(k) + "\r\n";
        if (k % 41 == 0) {
            text += "# note " + std::string(static_cast<std::size_t>(k), 'x') + "\r\n\r\n";
        }
        if (k == 150) {
            text += "1.505;   " + std::string(90, ' ') + "2.0;3;4\r\n"; // longer than a block
        }
        if (k == 200) {
            text += "2.005;bad;1;1\r\n";
        }
    }
    return text + "3.1;1;2;3";
}

TEST(CsvReader, FilesReadInBlocksMatchTheInMemoryParse) {
    TempDir dir;
    const std::string path = dir.file("blocks.csv");
    const std::string text = awkwardFileText();
    writeText(path, text);
    CsvReadOptions options;
    options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    const CsvReadResult expected = parseCsv(text, path, options);
    ASSERT_EQ(expected.report.skippedLines, 1U);
    ASSERT_EQ(expected.recording.sampleCount(), 302);
    for (const std::size_t blockBytes :
         {1UL, 7UL, 64UL, 1000UL, text.size(), kDefaultCsvBlockBytes}) {
        options.fileBlockBytes = blockBytes;
        const CsvReadResult read = readCsvFile(path, options);
        EXPECT_EQ(read.recording.ratesDps, expected.recording.ratesDps) << blockBytes;
        EXPECT_EQ(read.recording.timeS, expected.recording.timeS) << blockBytes;
        EXPECT_EQ(*read.recording.referenceDps, *expected.recording.referenceDps) << blockBytes;
        EXPECT_EQ(read.recording.channelNames, expected.recording.channelNames) << blockBytes;
        EXPECT_EQ(read.report.firstSkippedLineNumbers, expected.report.firstSkippedLineNumbers)
            << blockBytes;
        EXPECT_EQ(read.report.fsHz, 100.0) << blockBytes;
        EXPECT_EQ(read.report.delimiter, Delimiter::Semicolon) << blockBytes;
    }
}

TEST(CsvReader, FilesReadInBlocksReportTheSameErrors) {
    TempDir dir;
    const std::string path = dir.file("bad.csv");
    const std::string text = awkwardFileText();
    writeText(path, text);
    // The bad line: 2 header lines, 201 samples, 5 notes of 2 lines, the long line, then it.
    const std::size_t badLine = 2 + 201 + 5 * 2 + 1 + 1;
    const std::string message =
        path + ":" + std::to_string(badLine) + ":2: expected a number, found 'bad'";
    expectCsvError([&] { parseCsv(text, path, {}); }, badLine, 2, message);
    for (const std::size_t blockBytes : {1UL, 13UL, 64UL, 4096UL}) {
        CsvReadOptions options;
        options.fileBlockBytes = blockBytes;
        expectCsvError([&] { readCsvFile(path, options); }, badLine, 2, message);
    }
}

// A recorder's file after two board resets: 3 samples, a reset, 2 samples, a reset, 2
// samples; the time starts again at 0 in every segment. Line numbers: header 1, then data.
std::string segmentedFileText() {
    return "time_s,gyro1_dps,gyro2_dps\n"              // line 1
           "0,1,2\n0.01,3,4\n0.02,5,6\n" +             // lines 2-4
           segmentMarkerLine(2, 0.02) +                // line 5
           "0,7,8\n0.01,9,10\n" +                      // lines 6-7
           segmentMarkerLine(3, 0.01) +                // line 8
           "# a plain comment\n0,11,12\n0.01,13,14\n"; // lines 9-11
}

TEST(SegmentMarker, ReadsBackWhatTheRecordersWrite) {
    EXPECT_EQ(segmentMarkerLine(2, 12.5),
              "# segment 2: board reset after time_s=12.5 s, the samples below start again\n");
    EXPECT_EQ(segmentMarkerNumber(" segment 7: board reset after time_s=1 s"), 7);
    EXPECT_EQ(segmentMarkerNumber(" segment 1: there is no reset before segment 1"), std::nullopt);
    EXPECT_EQ(segmentMarkerNumber(" segment two: words"), std::nullopt);
    EXPECT_EQ(segmentMarkerNumber(" segment 3"), std::nullopt);
    EXPECT_EQ(segmentMarkerNumber(" segments are explained below"), std::nullopt);
}

TEST(SegmentMarker, TellsAReopenedPortFromABoardReset) {
    const auto comment = [](const std::string& line) {
        return std::string_view(line).substr(1, line.size() - 2); // without "#" and "\n"
    };
    const std::string reopened = reopenedMarkerLine(3, 4.25);
    EXPECT_EQ(reopened, "# segment 3: port reopened after a gap of 4.25 s, the samples below do "
                        "not continue the ones above\n");
    EXPECT_EQ(segmentMarkerNumber(comment(reopened)), 3);
    EXPECT_EQ(segmentMarkerCause(comment(reopened)), SegmentCause::PortReopened);
    EXPECT_EQ(segmentMarkerCause(comment(segmentMarkerLine(2, 1.5))), SegmentCause::BoardReset);
    // Words after the colon are what counts, not "port reopened" elsewhere in the line.
    EXPECT_EQ(segmentMarkerCause(" segment 2: board reset after time_s=1 s, port reopened after"),
              SegmentCause::BoardReset);
}

TEST(CsvReader, TheFirstMarkerErrorNamesAReopenedPort) {
    const std::string text = "time_s,gyro1_dps,gyro2_dps\n0,1,2\n0.01,3,4\n" + // lines 1-3
                             reopenedMarkerLine(2, 0.5) +                      // line 4
                             "0,5,6\n0.01,7,8\n";                              // lines 5-6
    expectCsvError([&] { parseCsv(text, "rec.csv", {}); }, 4, 0,
                   "rec.csv:4: a reopened port starts segment 2 here (the samples do not "
                   "continue the ones above): read one segment at a time (--segment N in "
                   "vgyro-cli, 'segment' in the column mapping)");
    CsvReadOptions second;
    second.segment = 2;
    const CsvReadResult read = parseCsv(text, "rec.csv", second);
    EXPECT_EQ(read.recording.ratesDps, (Eigen::MatrixXd(2, 2) << 5, 7, 6, 8).finished());
    EXPECT_EQ(read.report.segmentCount, 2);
}

TEST(CsvReader, AFileWithBoardResetsIsReadOneSegmentAtATime) {
    const std::string text = segmentedFileText();
    // Without a choice: an error at the first marker, not a time axis going back.
    expectCsvError([&] { parseCsv(text, "rec.csv", {}); }, 5, 0,
                   "rec.csv:5: a board reset starts segment 2 here (the time starts again): "
                   "read one segment at a time (--segment N in vgyro-cli, 'segment' in the "
                   "column mapping)");
    const std::vector<Eigen::MatrixXd> expectedRates = {
        (Eigen::MatrixXd(2, 3) << 1, 3, 5, 2, 4, 6).finished(),
        (Eigen::MatrixXd(2, 2) << 7, 9, 8, 10).finished(),
        (Eigen::MatrixXd(2, 2) << 11, 13, 12, 14).finished()};
    TempDir dir;
    const std::string path = dir.file("rec.csv");
    writeText(path, text);
    for (int segment = 1; segment <= 3; ++segment) {
        CsvReadOptions options;
        options.segment = segment;
        for (const std::size_t blockBytes : {1UL, 9UL, kDefaultCsvBlockBytes}) {
            options.fileBlockBytes = blockBytes;
            const CsvReadResult read = readCsvFile(path, options);
            EXPECT_EQ(read.recording.ratesDps, expectedRates[static_cast<std::size_t>(segment - 1)])
                << segment;
            EXPECT_EQ(read.recording.timeS[0], 0.0) << segment;
            EXPECT_EQ(read.report.segment, segment);
            EXPECT_EQ(read.report.segmentCount, 3);
        }
    }
    CsvReadOptions beyond;
    beyond.segment = 4;
    expectCsvError(
        [&] { parseCsv(text, "rec.csv", beyond); }, 0, 0,
        "rec.csv: segment 4 asked for, the file has 3 (the first, and one after each board "
        "reset or reopened port)");
    beyond.segment = 0;
    expectCsvError([&] { parseCsv(text, "rec.csv", beyond); }, 0, 0,
                   "rec.csv: segment must be 1 or more, got 0");
    // A file without markers is its own segment 1.
    CsvReadOptions first;
    first.segment = 1;
    EXPECT_EQ(parseCsv("t,a,b\n0,1,2\n1,3,4\n", "plain", first).report.segmentCount, 1);
}

TEST(CsvReader, LayoutDetectionSeesTenLinesWhateverTheBlockSize) {
    // Only the tenth content line shows the tab is not in every line by chance: with tabs
    // in 5 of 10 lines there is no majority, so the file is whitespace-separated.
    TempDir dir;
    const std::string path = dir.file("layout.csv");
    std::string text;
    for (int k = 0; k < 10; ++k) {
        text += k % 2 == 0 ? "1\t2\n" : "1 2\n";
    }
    writeText(path, text);
    CsvReadOptions options = withFs(1.0);
    options.fileBlockBytes = 4;
    EXPECT_EQ(readCsvFile(path, options).report.delimiter, Delimiter::Whitespace);
    options.fileBlockBytes = 0;
    expectCsvError([&] { readCsvFile(path, options); }, 0, 0,
                   path + ": the read block size must be > 0 bytes");
}

TEST(CsvReader, FileProgressEndsAtTheFileSizeAndCanCancel) {
    TempDir dir;
    const std::string path = dir.file("big.csv");
    const std::string text = manyLines(400000);
    writeText(path, text);
    std::vector<std::size_t> done;
    CsvReadOptions options = withFs(1.0);
    options.fileBlockBytes = 1U << 20U;
    options.progress = [&](std::size_t bytesDone, std::size_t bytesTotal) {
        EXPECT_EQ(bytesTotal, text.size());
        done.push_back(bytesDone);
        return true;
    };
    EXPECT_EQ(readCsvFile(path, options).report.dataLines, 400000U);
    ASSERT_GE(done.size(), 3U);
    EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
    EXPECT_EQ(done.back(), text.size());
    EXPECT_GT(std::count_if(done.begin(), done.end(),
                            [&](std::size_t d) { return d > 0 && d < text.size(); }),
              0);

    int calls = 0;
    options.progress = [&](std::size_t, std::size_t) { return ++calls < 3; };
    EXPECT_THROW(readCsvFile(path, options), CsvCancelled);
    EXPECT_EQ(calls, 3);
}

// --------------------------------------------------------------------- parallel parsing

// A recording of about 2 MB (several threads' pieces of a parse window): comments, blank
// lines and, where badEvery > 0, a bad line every badEvery samples. badLineNumbers gets the
// line numbers of the bad lines, counted while the text is built.
std::string parallelTestText(std::size_t samples, std::size_t badEvery,
                             std::vector<std::size_t>& badLineNumbers) {
    std::string text = "# fs_hz=100\ntime_s,gyro1,gyro2,ref_dps\n";
    std::size_t lineNumber = 3; // of the next line
    for (std::size_t k = 0; k < samples; ++k) {
        if (k % 997 == 0) {
            text += "# note at sample " + std::to_string(k) + "\n\n";
            lineNumber += 2;
        }
        if (badEvery > 0 && k % badEvery == badEvery - 1) {
            text += std::to_string(k) + "e-2,1.5,x" + std::to_string(k) + ",0\n";
            badLineNumbers.push_back(lineNumber++);
        }
        text += std::to_string(k) + "e-2," + std::to_string(0.001 * static_cast<double>(k)) + "," +
                std::to_string(-0.5 * static_cast<double>(k % 13)) + ",0.25\n";
        ++lineNumber;
    }
    return text;
}

// parallelTestText written to a file, and its parse by one thread that skips the bad lines:
// what every parallel parse of it must give.
struct SerialParseOfBadLines {
    SerialParseOfBadLines(const TempDir& dir, const std::string& name, std::size_t samples,
                          std::size_t badEvery)
        : text(parallelTestText(samples, badEvery, badLines))
        , path(dir.file(name)) {
        writeText(path, text);
        options.badLines = CsvReadOptions::BadLinePolicy::Skip;
        options.parseThreads = 1;
        serial = parseCsv(text, path, options);
    }
    // The text and its serial parse are what the test built: more than minBytes, the bad
    // lines skipped, every sample read up to the last stamp.
    void expectBuilt(std::size_t minBytes, std::size_t badLineCount, Eigen::Index samples,
                     double lastStampS) const {
        ASSERT_GT(text.size(), minBytes);
        ASSERT_EQ(badLines.size(), badLineCount);
        ASSERT_EQ(serial.recording.sampleCount(), samples);
        ASSERT_EQ(serial.report.skippedLines, badLineCount);
        EXPECT_EQ(serial.recording.timeS[samples - 1], lastStampS);
    }
    std::vector<std::size_t> badLines;
    std::string text;
    std::string path;
    CsvReadOptions options;
    CsvReadResult serial;
};

TEST(CsvReader, AParallelParseGivesTheSerialParsesSamplesAndReport) {
    TempDir dir;
    const SerialParseOfBadLines reference(dir, "parallel.csv", 60000, 3001);
    CsvReadOptions options = reference.options;
    ASSERT_NO_FATAL_FAILURE(reference.expectBuilt(1U << 20U, 19, 60000, 599.99));
    EXPECT_EQ(
        reference.serial.report.firstSkippedLineNumbers,
        std::vector<std::size_t>(reference.badLines.begin(), reference.badLines.begin() + 10));
    for (const std::size_t threads : {2UL, 3UL, kMaxCsvParseThreads}) {
        options.parseThreads = threads;
        for (const std::size_t blockBytes : {std::size_t{300000}, kDefaultCsvBlockBytes}) {
            options.fileBlockBytes = blockBytes;
            for (const CsvReadResult& parallel : {parseCsv(reference.text, reference.path, options),
                                                  readCsvFile(reference.path, options)}) {
                EXPECT_EQ(parallel.recording.ratesDps, reference.serial.recording.ratesDps)
                    << threads;
                EXPECT_EQ(parallel.recording.timeS, reference.serial.recording.timeS) << threads;
                EXPECT_EQ(*parallel.recording.referenceDps,
                          *reference.serial.recording.referenceDps);
                EXPECT_EQ(parallel.report.skippedLines, reference.serial.report.skippedLines);
                EXPECT_EQ(parallel.report.firstSkippedLineNumbers,
                          reference.serial.report.firstSkippedLineNumbers);
                EXPECT_EQ(parallel.report.maxTimeJitterS, reference.serial.report.maxTimeJitterS);
                EXPECT_EQ(parallel.report.fsHz, 100.0);
            }
        }
    }
}

TEST(CsvReader, AParallelParseReportsTheFirstBadLineInTheSecondHalf) {
    std::vector<std::size_t> unused;
    std::string text = parallelTestText(30000, 0, unused);
    const std::size_t lineCount =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    // Two bad lines past the middle: the first is the one reported, whoever parsed it.
    text += "300.01,1,2,3\n300.02,1,oops,3\n300.03,1,2,3\n300.04,nan,2,3\n300.05,1,2,3\n";
    const std::size_t firstBad = lineCount + 2;
    TempDir dir;
    const std::string path = dir.file("bad-late.csv");
    writeText(path, text);
    const std::string message =
        path + ":" + std::to_string(firstBad) + ":3: expected a number, found 'oops'";
    for (const std::size_t threads : {1UL, 2UL, 3UL}) {
        CsvReadOptions options;
        options.parseThreads = threads;
        expectCsvError([&] { parseCsv(text, path, options); }, firstBad, 3, message);
        expectCsvError([&] { readCsvFile(path, options); }, firstBad, 3, message);
        options.fileBlockBytes = 100000;
        expectCsvError([&] { readCsvFile(path, options); }, firstBad, 3, message);
    }
}

TEST(CsvReader, WindowsMergedWhileTheNextIsParsedGiveTheSerialParse) {
    // About 7 MB: several parse windows (2 MB each), so windows are merged while later ones
    // are parsed; bad lines in every window.
    TempDir dir;
    const SerialParseOfBadLines reference(dir, "windows.csv", 200000, 9001);
    CsvReadOptions options = reference.options;
    ASSERT_NO_FATAL_FAILURE(reference.expectBuilt(6U << 20U, 22, 200000, 1999.99));
    for (const std::size_t threads : {2UL, 3UL}) {
        options.parseThreads = threads;
        for (const CsvReadResult& parallel : {parseCsv(reference.text, reference.path, options),
                                              readCsvFile(reference.path, options)}) {
            EXPECT_EQ(parallel.recording.ratesDps, reference.serial.recording.ratesDps) << threads;
            EXPECT_EQ(parallel.recording.timeS, reference.serial.recording.timeS) << threads;
            EXPECT_EQ(parallel.report.firstSkippedLineNumbers,
                      reference.serial.report.firstSkippedLineNumbers);
            EXPECT_EQ(parallel.report.skippedLines, 22U);
        }
    }
    // Failing at the first bad line (in the first window) whatever the later windows hold.
    options.badLines = CsvReadOptions::BadLinePolicy::Fail;
    const std::string message = reference.path + ":" + std::to_string(reference.badLines.front()) +
                                ":3: expected a number, found 'x9000'";
    for (const std::size_t threads : {1UL, 2UL, 3UL}) {
        options.parseThreads = threads;
        expectCsvError([&] { parseCsv(reference.text, reference.path, options); },
                       reference.badLines.front(), 3, message);
        expectCsvError([&] { readCsvFile(reference.path, options); }, reference.badLines.front(), 3,
                       message);
    }
    // And at a bad line in the last window, after clean ones.
    std::vector<std::size_t> none;
    std::string clean = parallelTestText(200000, 0, none);
    const auto lastGood = static_cast<std::size_t>(std::count(clean.begin(), clean.end(), '\n'));
    clean += "2000.01,1,oops,3\n2000.02,1,2,3\n";
    writeText(reference.path, clean);
    const std::string lateMessage =
        reference.path + ":" + std::to_string(lastGood + 1) + ":3: expected a number, found 'oops'";
    for (const std::size_t threads : {2UL, 3UL}) {
        options.parseThreads = threads;
        expectCsvError([&] { readCsvFile(reference.path, options); }, lastGood + 1, 3, lateMessage);
    }
}

TEST(CsvReader, AFileWithShorterLinesThanItsFirstBlockGrowsItsStorage) {
    // The first block (4 KiB) holds 40 lines of about 100 bytes; the 200,000 after them are 6
    // bytes each: 16 times the lines its first block suggests, so the storage grows as the
    // lines come (several times), and must end as the counted parse of the same text does.
    const std::string zeros(30, '0');
    std::string text;
    for (int k = 0; k < 40; ++k) {
        text += "1." + zeros + "1,2." + zeros + ",-3." + zeros + "5\n";
    }
    for (int k = 0; k < 200000; ++k) {
        text += std::to_string(k % 10) + ",2,3\n";
    }
    TempDir dir;
    const std::string path = dir.file("shorter.csv");
    writeText(path, text);
    CsvReadOptions options = withFs(100.0);
    const CsvReadResult counted = parseCsv(text, path, options);
    ASSERT_EQ(counted.recording.sampleCount(), 200040);
    EXPECT_EQ(counted.recording.ratesDps(2, 0), -3.0);
    EXPECT_EQ(counted.recording.ratesDps(0, 200039), 9.0);
    for (const std::size_t blockBytes :
         {std::size_t{4096}, std::size_t{65536}, kDefaultCsvBlockBytes}) {
        options.fileBlockBytes = blockBytes;
        const CsvReadResult read = readCsvFile(path, options);
        EXPECT_EQ(read.recording.ratesDps, counted.recording.ratesDps) << blockBytes;
        EXPECT_EQ(read.recording.timeS, counted.recording.timeS) << blockBytes;
        EXPECT_EQ(read.report.dataLines, 200040U) << blockBytes;
    }
}

TEST(CsvReader, AParallelParseReadsTheChosenSegmentOnly) {
    // Segment markers in the first and second half of the text; segment 2 is the middle.
    std::string text = "time_s,gyro1,gyro2\n";
    Eigen::MatrixXd expected(2, 20000);
    for (int segment = 1; segment <= 3; ++segment) {
        if (segment > 1) {
            text += segmentMarkerLine(segment, 199.99);
        }
        for (int k = 0; k < 20000; ++k) {
            const double a = segment * 1000 + k * 0.5;
            text += std::to_string(k) + "e-2," + shortestNumberText(a) + ",-1\n";
            if (segment == 2) {
                expected(0, k) = a;
                expected(1, k) = -1.0;
            }
        }
    }
    ASSERT_GT(text.size(), 1U << 20U);
    for (const std::size_t threads : {1UL, 2UL, 5UL}) {
        CsvReadOptions options;
        options.segment = 2;
        options.parseThreads = threads;
        const CsvReadResult read = parseCsv(text, "seg", options);
        EXPECT_EQ(read.recording.ratesDps, expected) << threads;
        EXPECT_EQ(read.report.segmentCount, 3) << threads;
        EXPECT_EQ(read.recording.timeS[0], 0.0);
    }
}

// The kernel's transparent huge pages on request ("[madvise]" or "[always]" in sysfs), else
// nullopt: the huge-page tests then have nothing to observe.
std::optional<bool> hugePagesOnRequest() {
    std::ifstream modes("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    if (!std::getline(modes, line)) {
        return std::nullopt;
    }
    return line.find("[madvise]") != std::string::npos ||
           line.find("[always]") != std::string::npos;
}

// The bytes of [data, data + bytes) in mappings the kernel marks as advised for huge pages
// ("hg" in their VmFlags in /proc/self/smaps: the advice splits a buffer's mapping at the huge
// pages' boundaries). Whether the kernel then finds free 2 MiB pages depends on the machine's
// memory; the mark is what the advice itself does.
std::size_t hugePageAdvisedBytesIn(const void* data, std::size_t bytes) {
    const auto first = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t last = first + bytes;
    std::ifstream smaps("/proc/self/smaps");
    std::uintptr_t overlap = 0;
    std::size_t advised = 0;
    for (std::string line; std::getline(smaps, line);) {
        std::uintptr_t begin = 0;
        std::uintptr_t end = 0;
        char dash = 0;
        std::istringstream fields(line);
        if (fields >> std::hex >> begin >> dash >> end && dash == '-') {
            overlap =
                begin < last && first < end ? std::min(end, last) - std::max(begin, first) : 0;
        } else if (overlap > 0 && line.starts_with("VmFlags:") &&
                   (line + ' ').find(" hg ") != std::string::npos) {
            advised += overlap;
        }
    }
    return advised;
}

// The whole 2 MiB runs inside [data, data + bytes) [bytes].
std::size_t wholeHugePagesIn(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20U;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) / kHuge * kHuge;
    const std::uintptr_t end = (begin + bytes) / kHuge * kHuge;
    return end > first ? end - first : 0;
}

TEST(HugePages, AdvisedStorageIsMarkedForThemAndKeepsItsValues) {
    // Buffers shorter than a huge page, unaligned ones and none at all are accepted as they are.
    adviseHugePages(nullptr, 1U << 30U);
    std::vector<double> shortBuffer(1000, 1.5);
    adviseHugePages(shortBuffer.data() + 1, 999 * sizeof(double));
    EXPECT_EQ(shortBuffer[999], 1.5);

    // 64 MiB: beyond glibc's largest mmap threshold (32 MiB), so a mapping of its own, never
    // heap pages already in use.
    constexpr std::size_t kBytes = std::size_t{64} << 20U;
    constexpr auto kValues = static_cast<Eigen::Index>(kBytes / sizeof(double));
    Eigen::VectorXd values = hugePagedVector(kValues);
    ASSERT_EQ(values.size(), kValues);
    values = Eigen::VectorXd::LinSpaced(kValues, -1.0, 1.0);
    EXPECT_EQ(values, Eigen::VectorXd::LinSpaced(kValues, -1.0, 1.0));
    const std::optional<bool> onRequest = hugePagesOnRequest();
    if (!onRequest || !*onRequest) {
        GTEST_SKIP() << "no transparent huge pages on request here";
    }
    // 31 or 32 whole runs, all of them advised (a neighbouring advised mapping may add more).
    const std::size_t whole = wholeHugePagesIn(values.data(), kBytes);
    EXPECT_GE(whole, 31 * (std::size_t{2} << 20U));
    EXPECT_GE(hugePageAdvisedBytesIn(values.data(), kBytes), whole);
}

TEST(CsvReader, StoresALongRecordingOnHugePages) {
    const std::optional<bool> onRequest = hugePagesOnRequest();
    if (!onRequest || !*onRequest) {
        GTEST_SKIP() << "no transparent huge pages on request here";
    }
    TempDir dir;
    const std::string path = dir.file("long.csv");
    // 1.5 M x 3 rates: 34 MiB of samples, a mapping of its own (as above).
    writeText(path, manyLines(1500000));
    const CsvReadResult read = readCsvFile(path, withFs(2.0));
    ASSERT_EQ(read.recording.sampleCount(), 1500000);
    const auto bytes = static_cast<std::size_t>(read.recording.ratesDps.size()) * sizeof(double);
    const std::size_t whole = wholeHugePagesIn(read.recording.ratesDps.data(), bytes);
    EXPECT_GE(whole, 16 * (std::size_t{2} << 20U));
    EXPECT_GE(hugePageAdvisedBytesIn(read.recording.ratesDps.data(), bytes), whole);
    EXPECT_EQ(read.recording.ratesDps(1, 1499999), 1.23456789);
}

TEST(CsvReader, ReadsAPipe) {
    TempDir dir;
    const std::string path = dir.file("pipe");
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    const std::string text = manyLines(20000);
    std::thread writer([&] { writeText(path, text); });
    const CsvReadResult result = readCsvFile(path, withFs(2.0));
    writer.join();
    EXPECT_EQ(result.recording.sampleCount(), 20000);
    EXPECT_EQ(result.recording.ratesDps(1, 19999), 1.23456789);
}

TEST(AtomicFileWriter, CommitReplacesTheTarget) {
    TempDir dir;
    const std::string path = dir.file("target.txt");
    writeText(path, "old content\n");
    {
        AtomicFileWriter writer(path);
        writer.stream() << "new content\n";
        EXPECT_EQ(readText(path), "old content\n"); // not visible before commit
        writer.commit();
        EXPECT_THROW(writer.commit(), std::logic_error);
    }
    EXPECT_EQ(readText(path), "new content\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"target.txt"});
}

TEST(AtomicFileWriter, NoCommitLeavesTheTargetAndNoTemporaryFile) {
    TempDir dir;
    const std::string path = dir.file("target.txt");
    writeText(path, "old content\n");
    {
        AtomicFileWriter writer(path);
        writer.stream() << "half";
        EXPECT_EQ(dir.entries().size(), 2U); // target and the temporary file
        EXPECT_TRUE(writer.temporaryPath().starts_with(path + ".tmp."));
    }
    EXPECT_EQ(readText(path), "old content\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"target.txt"});
}

TEST(AtomicFileWriter, ExceptionInTheWriteCallbackKeepsTheTarget) {
    TempDir dir;
    const std::string path = dir.file("target.txt");
    writeText(path, "old content\n");
    EXPECT_THROW(writeFileAtomically(path,
                                     [](std::ostream& out) {
                                         out << std::string(200000, 'x'); // past the buffer
                                         throw std::runtime_error("interrupted");
                                     }),
                 std::runtime_error);
    EXPECT_EQ(readText(path), "old content\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"target.txt"});
}

TEST(AtomicFileWriter, CreatesANewFileWithLargeContent) {
    TempDir dir;
    const std::string path = dir.file("new.txt");
    const std::string content = std::string(300000, 'a') + "end";
    writeFileAtomically(path, [&](std::ostream& out) {
        out << 'x';
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
    });
    EXPECT_EQ(readText(path), "x" + content);
}

TEST(AtomicFileWriter, FailureNamesThePath) {
    TempDir dir;
    const std::string path = dir.file("no_such_dir/target.txt");
    try {
        AtomicFileWriter writer(path);
        FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
    }
}

TEST(AtomicFileWriter, RenameOntoADirectoryFailsAndCleansUp) {
    TempDir dir;
    const std::string path = dir.file("occupied");
    fs::create_directory(path);
    fs::create_directory(path + "/child"); // a non-empty directory cannot be replaced
    {
        AtomicFileWriter writer(path);
        writer.stream() << "data";
        EXPECT_THROW(writer.commit(), std::system_error);
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"occupied"});
}

TEST(FdStreamBuf, RemembersTheFirstWriteError) {
    const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        GTEST_SKIP() << "/dev/full is not available";
    }
    {
        FdStreamBuf buffer(fd);
        std::ostream out(&buffer);
        out << std::string(100000, 'x'); // more than the buffer: reaches write(2)
        out.flush();
        EXPECT_FALSE(out.good());
        EXPECT_EQ(buffer.writeError(), ENOSPC);
    }
    ::close(fd);
}

// --------------------------------------------------------------------------- noise header

TEST(NoiseHeader, WrittenLinesReadBackToTheSameArray) {
    Eigen::MatrixXd correlation(3, 3);
    correlation << 1.0, 0.2, -0.1, 0.2, 1.0, 0.3, -0.1, 0.3, 1.0;
    const GyroArrayModel array({{0.1, 0.01}, {0.2, 0.02}, {0.15, 0.0}}, 100.0, correlation);
    TempDir dir;
    const std::string path = dir.file("rec.csv");
    {
        std::ofstream out(path);
        out << "# title line without a value\n";
        for (const std::string& line : noiseHeaderLines(array)) {
            out << "# " << line << "\r\n";
        }
        out << "time_s,g1,g2,g3\n# arw_deg_per_sqrt_h=99\n";
    }
    const HeaderParameters header = readHeaderParameters(path);
    EXPECT_EQ(header.count("title line without a value"), 0u);
    const auto noise = noiseFromHeader(header, 3);
    ASSERT_TRUE(noise);
    // 0.1 (deg/s)/sqrt(Hz) is 6 deg/sqrt(h); 0.01 (deg/s)/sqrt(s) is 36*60 = 2160 deg/h/sqrt(h).
    EXPECT_DOUBLE_EQ(noise->arwDegPerSqrtHour[0], 6.0);
    EXPECT_DOUBLE_EQ(noise->arwDegPerSqrtHour[1], 12.0);
    EXPECT_DOUBLE_EQ(noise->rrwDegPerHourPerSqrtHour[1], 4320.0);
    EXPECT_EQ(noise->rrwDegPerHourPerSqrtHour[2], 0.0);
    ASSERT_TRUE(noise->arwCorrelation);
    EXPECT_EQ(*noise->arwCorrelation, correlation);
}

TEST(NoiseHeader, OneValueForAllAndClearErrors) {
    HeaderParameters header = {{kArwHeaderKey, "6.2"}, {kRrwHeaderKey, "100"}};
    const auto noise = noiseFromHeader(header, 4);
    ASSERT_TRUE(noise);
    EXPECT_EQ(noise->arwDegPerSqrtHour, std::vector<double>(4, 6.2));
    EXPECT_FALSE(noise->arwCorrelation);
    EXPECT_FALSE(noiseFromHeader({}, 4));

    const auto message = [](const HeaderParameters& h, int n) {
        try {
            noiseFromHeader(h, n);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({{kArwHeaderKey, "6.2"}}, 4).find("no rrw_deg_per_h_per_sqrt_h"),
              std::string::npos);
    EXPECT_NE(message({{kArwHeaderKey, "6.2,x"}, {kRrwHeaderKey, "1"}}, 2).find("'x'"),
              std::string::npos);
    EXPECT_NE(message({{kArwHeaderKey, "1,2,3"}, {kRrwHeaderKey, "1"}}, 2).find("expected 1 or 2"),
              std::string::npos);
    header[kCorrelationHeaderKey] = "0.1,0.2";
    EXPECT_NE(message(header, 3).find("expected 3"), std::string::npos);
}

// --------------------------------------------------------------------------------- tables

Table sampleTable() {
    Table table("Table 2: constant 25 deg/s",
                {{"model", 6}, {"q_omega [deg/h]", 3}, {"1-sigma error [deg/s]", 5}});
    table.addComment("source: sim seed=7");
    table.addRow({"direct", 1e8, 1.45583});
    table.addRow({"differencing", kNaN, 0.597412});
    table.addRow({"a,\"b\"", 10.0, 25.0});
    return table;
}

TEST(Table, AlignedOutput) {
    std::ostringstream out;
    sampleTable().writeAligned(out);
    EXPECT_EQ(out.str(), "Table 2: constant 25 deg/s\n"
                         "# source: sim seed=7\n"
                         "model         q_omega [deg/h]  1-sigma error [deg/s]\n"
                         "------------  ---------------  ---------------------\n"
                         "direct                  1e+08                 1.4558\n"
                         "differencing                -                0.59741\n"
                         "a,\"b\"                      10                     25\n");
}

TEST(Table, CellDisplayTextAndColumnKinds) {
    const Table table = sampleTable();
    EXPECT_EQ(table.displayText(0, 2), "1.4558");
    EXPECT_EQ(table.displayText(1, 1), "-");
    EXPECT_EQ(table.displayText(2, 0), "a,\"b\"");
    EXPECT_FALSE(table.isNumericColumn(0));
    EXPECT_TRUE(table.isNumericColumn(2));
    EXPECT_THROW(table.displayText(3, 0), std::out_of_range);
    EXPECT_THROW(table.displayText(0, 3), std::out_of_range);
}

TEST(Table, CsvOutput) {
    std::ostringstream out;
    sampleTable().writeCsv(out);
    EXPECT_EQ(out.str(), "# Table 2: constant 25 deg/s\n"
                         "# source: sim seed=7\n"
                         "model,q_omega [deg/h],1-sigma error [deg/s]\n"
                         "direct,100000000,1.45583\n"
                         "differencing,,0.59741200000000005\n"
                         "\"a,\"\"b\"\"\",10,25\n");
}

TEST(Table, CsvNumbersReadBackExactly) {
    // %.17g: every double survives the text (the aligned table rounds to the column's digits).
    Table table("round trip", {{"x [1]", 3}});
    const std::vector<double> values = {0.1, 1.0 / 3.0, 6.02214076e23, -2.5e-300,
                                        1.4558300000000001};
    for (const double v : values) {
        table.addRow({v});
    }
    std::ostringstream out;
    table.writeCsv(out);
    std::istringstream in(out.str());
    std::string line;
    std::getline(in, line); // title
    std::getline(in, line); // header
    for (const double v : values) {
        ASSERT_TRUE(std::getline(in, line));
        EXPECT_EQ(std::stod(line), v) << line;
    }
}

TEST(Table, NoValueShowsItsReasonInTextAndIsEmptyInCsv) {
    Table table("bandwidths", {{"model"}, {"bandwidth [Hz]", 4}});
    table.addRow({"direct", 1.23456});
    table.addRow({"direct", Table::NoValue{"> Nyquist"}});
    table.addRow({"gyro 1", Table::NoValue{"n/a"}});
    EXPECT_TRUE(table.isNumericColumn(1));
    EXPECT_EQ(table.displayText(1, 1), "> Nyquist");
    EXPECT_EQ(table.displayText(2, 1), "n/a");
    std::ostringstream aligned;
    table.writeAligned(aligned);
    EXPECT_EQ(aligned.str(), "bandwidths\n"
                             "model   bandwidth [Hz]\n"
                             "------  --------------\n"
                             "direct           1.235\n"
                             "direct       > Nyquist\n"
                             "gyro 1             n/a\n");
    std::ostringstream csv;
    table.writeCsv(csv);
    EXPECT_EQ(csv.str(),
              "# bandwidths\nmodel,bandwidth [Hz]\ndirect,1.2345600000000001\ndirect,\ngyro 1,\n");
}

TEST(Table, MarkdownOutput) {
    std::ostringstream out;
    sampleTable().writeMarkdown(out);
    EXPECT_EQ(out.str(), "### Table 2: constant 25 deg/s\n"
                         "\n"
                         "- source: sim seed=7\n"
                         "\n"
                         "| model        | q_omega [deg/h] | 1-sigma error [deg/s] |\n"
                         "|:-------------|----------------:|----------------------:|\n"
                         "| direct       |           1e+08 |                1.4558 |\n"
                         "| differencing |               - |               0.59741 |\n"
                         "| a,\"b\"        |              10 |                    25 |\n");
}

TEST(Table, MarkdownEscapesPipesAndUnicodeKeepsAlignment) {
    Table table("", {{"rate [°/s]", 3}, {"note", 6}});
    table.addRow({1.5, "a|b"});
    std::ostringstream aligned;
    table.writeAligned(aligned);
    EXPECT_EQ(aligned.str(), "rate [°/s]  note\n"
                             "----------  ----\n"
                             "       1.5  a|b\n");
    std::ostringstream markdown;
    table.writeMarkdown(markdown);
    EXPECT_EQ(markdown.str(), "| rate [°/s] | note |\n"
                              "|-----------:|:-----|\n"
                              "|        1.5 | a\\|b |\n");
}

TEST(Table, RejectsMalformedInput) {
    EXPECT_THROW(Table("t", {}), std::invalid_argument);
    EXPECT_THROW(Table("t", {{"x", 0}}), std::invalid_argument);
    EXPECT_THROW(Table("t", {{"x", 18}}), std::invalid_argument);
    Table table("t", {{"x", 3}, {"y", 3}});
    EXPECT_THROW(table.addRow({1.0}), std::invalid_argument);
    EXPECT_THROW(table.addRow({"two\nlines", 1.0}), std::invalid_argument);
    EXPECT_THROW(table.addComment("a\nb"), std::invalid_argument);
}

TEST(CsvLayoutDetection, HeaderNamesDelimiterAndFirstDataLine) {
    const CsvLayout layout =
        detectCsvLayout("# fs_hz=100\n\ntime_s;g1;g2\n0;1;2\n0.01;1;2\n", "a.csv", {});
    EXPECT_EQ(layout.delimiter, Delimiter::Semicolon);
    EXPECT_TRUE(layout.hasHeader);
    EXPECT_EQ(layout.columnNames, (std::vector<std::string>{"time_s", "g1", "g2"}));
    EXPECT_EQ(layout.columnCount, 3U);
    EXPECT_EQ(layout.firstDataLine, 4U); // comment, blank line, header, then data
}

TEST(CsvLayoutDetection, PinnedOptionsWinAndNoHeaderMeansNoNames) {
    CsvReadOptions options;
    options.hasHeader = false;
    options.commentPrefix = "%";
    const CsvLayout layout = detectCsvLayout("% note\n1 2 3 4\n5 6 7 8\n", "b.txt", options);
    EXPECT_EQ(layout.delimiter, Delimiter::Whitespace);
    EXPECT_FALSE(layout.hasHeader);
    EXPECT_TRUE(layout.columnNames.empty());
    EXPECT_EQ(layout.columnCount, 4U);
    EXPECT_EQ(layout.firstDataLine, 2U);
}

TEST(CsvLayoutDetection, TextWithoutContentLinesNamesTheSource) {
    try {
        detectCsvLayout("# only a comment\n\n", "empty.csv", {});
        FAIL() << "expected a CsvError";
    } catch (const CsvError& error) {
        EXPECT_EQ(error.file(), "empty.csv");
        EXPECT_EQ(std::string(error.what()), "empty.csv: no data lines");
    }
}

TEST(CsvDelimiterNames, RoundTripAndUnknownNames) {
    for (const Delimiter d :
         {Delimiter::Comma, Delimiter::Semicolon, Delimiter::Tab, Delimiter::Whitespace}) {
        EXPECT_EQ(delimiterFromName(delimiterName(d)), d);
    }
    EXPECT_EQ(delimiterName(Delimiter::Tab), "tab");
    EXPECT_FALSE(delimiterFromName("pipe").has_value());
    EXPECT_FALSE(delimiterFromName("").has_value());
}

} // namespace
} // namespace vgyro
