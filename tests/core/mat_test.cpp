// Tests of core/io/mat_file: fixtures are written with matio's own API, not through
// writeMatFile, so reader and writer are checked independently.

#include "core/io/mat_file.hpp"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <matio.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
                ("vgyro_mat_test_" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
        fs::create_directories(path_);
    }
    ~TempDir() {
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add);
        fs::remove_all(path_);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const fs::path& path() const { return path_; }
    std::size_t entryCount() const {
        return static_cast<std::size_t>(
            std::distance(fs::directory_iterator(path_), fs::directory_iterator()));
    }

private:
    fs::path path_;
};

// A MAT file written variable by variable with matio directly.
class MatFixture {
public:
    MatFixture(const std::string& path, mat_ft version)
        : mat_(Mat_CreateVer(path.c_str(), nullptr, version)) {}
    ~MatFixture() { close(); }
    MatFixture(const MatFixture&) = delete;
    MatFixture& operator=(const MatFixture&) = delete;

    bool isOpen() const { return mat_ != nullptr; }

    template <typename T>
    void add(const std::string& name, matio_classes classType, matio_types dataType,
             std::size_t rows, std::size_t cols, std::vector<T> data,
             matio_compression compression = MAT_COMPRESSION_NONE) {
        write(create(name, classType, dataType, rows, cols, data.data(), 0), compression);
    }

    void write(matvar_t* var, matio_compression compression = MAT_COMPRESSION_NONE) {
        ASSERT_NE(var, nullptr);
        EXPECT_EQ(Mat_VarWrite(mat_, var, compression), 0);
        Mat_VarFree(var);
    }

    static matvar_t* create(const std::string& name, matio_classes classType, matio_types dataType,
                            std::size_t rows, std::size_t cols, void* data, int flags) {
        std::size_t dims[2] = {rows, cols};
        return Mat_VarCreate(name.c_str(), classType, dataType, 2, dims, data, flags);
    }

    void close() {
        if (mat_) {
            Mat_Close(mat_);
            mat_ = nullptr;
        }
    }

private:
    mat_t* mat_;
};

constexpr std::size_t kSamples = 50;
constexpr double kFsHz = 100.0;

// Samples in rows: [time, g1, g2, g3] (column-major as MATLAB stores it); gyros oscillate,
// so only the time column increases.
std::vector<double> rowSamples() {
    std::vector<double> data(kSamples * 4);
    for (std::size_t k = 0; k < kSamples; ++k) {
        data[k] = static_cast<double>(k) / kFsHz;
        for (std::size_t g = 1; g < 4; ++g) {
            data[g * kSamples + k] =
                std::sin(0.7 * static_cast<double>(k) + static_cast<double>(g));
        }
    }
    return data;
}

// The same signals with one sample per column: 4 x K.
std::vector<double> transposed(const std::vector<double>& rows, std::size_t signals) {
    std::vector<double> columns(rows.size());
    for (std::size_t k = 0; k < kSamples; ++k) {
        for (std::size_t s = 0; s < signals; ++s) {
            columns[k * signals + s] = rows[s * kSamples + k];
        }
    }
    return columns;
}

void expectSamples(const MatReadResult& result, const std::vector<double>& rows) {
    const Recording& r = result.recording;
    ASSERT_EQ(r.gyroCount(), 3);
    ASSERT_EQ(r.sampleCount(), static_cast<Eigen::Index>(kSamples));
    for (std::size_t k = 0; k < kSamples; ++k) {
        const auto kk = static_cast<Eigen::Index>(k);
        EXPECT_EQ(r.timeS[kk], rows[k]);
        for (Eigen::Index g = 0; g < 3; ++g) {
            EXPECT_EQ(r.ratesDps(g, kk), rows[static_cast<std::size_t>(g + 1) * kSamples + k]);
        }
    }
    EXPECT_NEAR(r.fsHz, kFsHz, 1e-9);
    EXPECT_TRUE(result.report.fsEstimated);
    EXPECT_EQ(result.report.timeColumn, std::optional<std::size_t>(1));
}

struct VersionCase {
    mat_ft version;
    matio_compression compression;
    const char* label;
};

class MatVersions : public testing::TestWithParam<VersionCase> {};

TEST_P(MatVersions, SamplesInRowsWithTimeFirstAreDetected) {
    TempDir dir;
    const std::string path = dir.file("rows.mat");
    {
        MatFixture mat(path, GetParam().version);
        ASSERT_TRUE(mat.isOpen());
        mat.add("data", MAT_C_DOUBLE, MAT_T_DOUBLE, kSamples, 4, rowSamples(),
                GetParam().compression);
    }
    const MatReadResult result = readMatFile(path, {});
    expectSamples(result, rowSamples());
    EXPECT_TRUE(result.report.samplesInRows);
    EXPECT_EQ(result.report.variable, "data");
    EXPECT_EQ(result.recording.channelNames, (std::vector<std::string>{"gyro1", "gyro2", "gyro3"}));
    EXPECT_EQ(result.recording.provenance, "mat:" + path + ":data");
}

TEST_P(MatVersions, SimulinkToFileLayoutHasSamplesInColumns) {
    TempDir dir;
    const std::string path = dir.file("columns.mat");
    {
        MatFixture mat(path, GetParam().version);
        ASSERT_TRUE(mat.isOpen());
        mat.add("ans", MAT_C_DOUBLE, MAT_T_DOUBLE, 4, kSamples, transposed(rowSamples(), 4),
                GetParam().compression);
    }
    const MatReadResult result = readMatFile(path, {});
    expectSamples(result, rowSamples());
    EXPECT_FALSE(result.report.samplesInRows);
}

INSTANTIATE_TEST_SUITE_P(Mat, MatVersions,
                         testing::Values(VersionCase{MAT_FT_MAT4, MAT_COMPRESSION_NONE, "v4"},
                                         VersionCase{MAT_FT_MAT5, MAT_COMPRESSION_NONE, "v5"},
                                         VersionCase{MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, "v7"}),
                         [](const auto& testInfo) { return std::string(testInfo.param.label); });

TEST(MatReader, ReadsV73WhenMatioHasHdf5) {
    TempDir dir;
    const std::string path = dir.file("v73.mat");
    {
        MatFixture mat(path, MAT_FT_MAT73);
        if (!mat.isOpen()) {
            GTEST_SKIP() << "matio built without HDF5";
        }
        mat.add("data", MAT_C_DOUBLE, MAT_T_DOUBLE, kSamples, 4, rowSamples());
    }
    expectSamples(readMatFile(path, {}), rowSamples());
}

TEST(MatReader, Int16WithoutTimeUsesTheGivenSampleRate) {
    TempDir dir;
    const std::string path = dir.file("int16.mat");
    std::vector<std::int16_t> data(3 * kSamples); // 3 x K: samples in columns
    for (std::size_t i = 0; i < data.size(); ++i) {
        data[i] = static_cast<std::int16_t>((i * 7919) % 2001) - 1000; // scrambled, signed
    }
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.add("raw", MAT_C_INT16, MAT_T_INT16, 3, kSamples, data);
    }
    MatReadOptions options;
    options.fsHz = 50.0;
    const MatReadResult result = readMatFile(path, options);
    const Recording& r = result.recording;
    ASSERT_EQ(r.gyroCount(), 3);
    ASSERT_EQ(r.sampleCount(), static_cast<Eigen::Index>(kSamples));
    for (std::size_t i = 0; i < data.size(); ++i) {
        EXPECT_EQ(r.ratesDps(static_cast<Eigen::Index>(i % 3), static_cast<Eigen::Index>(i / 3)),
                  static_cast<double>(data[i]));
    }
    EXPECT_FALSE(result.report.timeColumn);
    EXPECT_EQ(r.fsHz, 50.0);
    EXPECT_EQ(r.timeS[10], 10.0 / 50.0);
}

TEST(MatReader, SingleClassWithExplicitColumnsAndNoSimulinkTime) {
    TempDir dir;
    const std::string path = dir.file("single.mat");
    // K x 3 with an increasing first column that is a gyro here, and a reference column.
    std::vector<float> data(kSamples * 3);
    for (std::size_t k = 0; k < kSamples; ++k) {
        data[k] = 0.25f * static_cast<float>(k);
        data[kSamples + k] = -0.5f * static_cast<float>(k % 5);
        data[2 * kSamples + k] = 1.5f;
    }
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.add("x", MAT_C_SINGLE, MAT_T_SINGLE, kSamples, 3, data, MAT_COMPRESSION_ZLIB);
    }
    MatReadOptions options;
    options.simulinkLayout = false;
    options.fsHz = 10.0;
    options.orientation = MatOrientation::SamplesInRows;
    options.referenceColumn = ColumnRef::byIndex(3);
    const MatReadResult result = readMatFile(path, options);
    const Recording& r = result.recording;
    ASSERT_EQ(r.gyroCount(), 2);
    ASSERT_TRUE(r.referenceDps);
    EXPECT_EQ(r.ratesDps(0, 9), 2.25);
    EXPECT_EQ(r.ratesDps(1, 9), -2.0);
    EXPECT_EQ((*r.referenceDps)[9], 1.5);
    EXPECT_EQ(result.report.gyroColumns, (std::vector<std::size_t>{1, 2}));
}

// A field variable for a struct (matio copies the data and the struct frees it).
matvar_t* doubleField(std::size_t rows, std::size_t cols, std::vector<double> data) {
    return MatFixture::create("", MAT_C_DOUBLE, MAT_T_DOUBLE, rows, cols, data.data(), 0);
}

matvar_t* structOf(const std::string& name, const std::vector<const char*>& fields,
                   const std::vector<matvar_t*>& values) {
    std::size_t dims[2] = {1, 1};
    matvar_t* s =
        Mat_VarCreateStruct(name.c_str(), 2, dims, const_cast<const char**>(fields.data()),
                            static_cast<unsigned>(fields.size()));
    for (std::size_t f = 0; f < fields.size(); ++f) {
        Mat_VarSetStructFieldByName(s, fields[f], 0, values[f]);
    }
    return s;
}

std::vector<double> timeColumn() {
    const std::vector<double> rows = rowSamples();
    return {rows.begin(), rows.begin() + kSamples};
}

std::vector<double> gyroColumns() {
    const std::vector<double> rows = rowSamples();
    return {rows.begin() + kSamples, rows.end()};
}

TEST(MatReader, SimulinkStructureWithTime) {
    TempDir dir;
    const std::string path = dir.file("struct.mat");
    {
        MatFixture mat(path, MAT_FT_MAT5);
        matvar_t* signals = structOf("", {"values"}, {doubleField(kSamples, 3, gyroColumns())});
        mat.write(structOf("logsout", {"time", "signals"},
                           {doubleField(kSamples, 1, timeColumn()), signals}));
    }
    const std::vector<MatVariableInfo> list = listMatVariables(path);
    std::vector<std::string> names;
    for (const MatVariableInfo& info : list) {
        names.push_back(info.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"logsout", "logsout.time", "logsout.signals",
                                               "logsout.signals.values"}));
    EXPECT_EQ(list[3].dimensions, (std::vector<std::size_t>{kSamples, 3}));
    EXPECT_TRUE(list[3].isRealNumeric);
    EXPECT_FALSE(list[0].isRealNumeric);
    EXPECT_EQ(list[0].className, "struct");

    expectSamples(readMatFile(path, {}), rowSamples());
}

TEST(MatReader, TimeseriesLikeStructWithDataAlongColumns) {
    TempDir dir;
    const std::string path = dir.file("ts.mat");
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.write(structOf("ts", {"Time", "Data"},
                           {doubleField(1, kSamples, timeColumn()),
                            doubleField(3, kSamples, transposed(gyroColumns(), 3))}),
                  MAT_COMPRESSION_ZLIB);
    }
    MatReadOptions options;
    options.variable = "ts";
    expectSamples(readMatFile(path, options), rowSamples());
}

TEST(MatReader, StructFieldByDottedName) {
    TempDir dir;
    const std::string path = dir.file("field.mat");
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.write(structOf("s", {"raw"}, {doubleField(kSamples, 4, rowSamples())}));
    }
    MatReadOptions options;
    options.variable = "s.raw";
    expectSamples(readMatFile(path, options), rowSamples());
}

std::string readError(const std::string& path, const MatReadOptions& options) {
    try {
        readMatFile(path, options);
    } catch (const MatError& error) {
        return error.what();
    }
    return "no error";
}

MatReadOptions variable(const std::string& name) {
    MatReadOptions options;
    options.variable = name;
    return options;
}

class MatErrors : public testing::Test {
protected:
    void SetUp() override {
        MatFixture mat(path_, MAT_FT_MAT5);
        mat.add("a", MAT_C_DOUBLE, MAT_T_DOUBLE, kSamples, 4, rowSamples());
        mat.add("b", MAT_C_DOUBLE, MAT_T_DOUBLE, kSamples, 4, rowSamples());
        const std::string text = "hello";
        mat.add("txt", MAT_C_CHAR, MAT_T_UINT8, 1, text.size(),
                std::vector<char>(text.begin(), text.end()));
        std::vector<double> re(4, 1.0);
        std::vector<double> im(4, 2.0);
        mat_complex_split_t split{re.data(), im.data()};
        mat.write(MatFixture::create("z", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, 2, &split, MAT_F_COMPLEX));
        std::size_t dims[2] = {1, 1};
        matvar_t* cell = Mat_VarCreate("c", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
        Mat_VarSetCell(cell, 0, doubleField(1, 1, {3.0}));
        mat.write(cell);
    }

    TempDir dir_;
    std::string path_ = dir_.file("errors.mat");
};

TEST_F(MatErrors, NonNumericClassesAreNamed) {
    EXPECT_EQ(readError(path_, variable("txt")),
              path_ + ": variable 'txt' is char, expected a real numeric matrix");
    EXPECT_EQ(readError(path_, variable("c")),
              path_ + ": variable 'c' is cell, expected a real numeric matrix");
    EXPECT_EQ(readError(path_, variable("z")),
              path_ + ": variable 'z' is complex double, expected a real numeric matrix");
}

TEST_F(MatErrors, UnknownVariableListsTheAvailableOnes) {
    const std::string message = readError(path_, variable("gyro"));
    EXPECT_NE(message.find("variable 'gyro' not found"), std::string::npos) << message;
    for (const char* listed :
         {"a (double)", "b (double)", "txt (char)", "z (complex double)", "c (cell)"}) {
        EXPECT_NE(message.find(listed), std::string::npos) << message;
    }
}

TEST_F(MatErrors, TwoCandidateMatricesAreAmbiguous) {
    EXPECT_EQ(readError(path_, {}),
              path_ + ": several variables could be the recording: a, b (choose one)");
    EXPECT_EQ(readMatFile(path_, variable("b")).report.variable, "b");
}

TEST(MatReader, MissingAndForeignFiles) {
    TempDir dir;
    EXPECT_EQ(readError(dir.file("none.mat"), {}), dir.file("none.mat") + ": no such file");
    const std::string text = dir.file("text.mat");
    std::ofstream(text) << "time,g1,g2\n0,1,2\n";
    EXPECT_NE(readError(text, {}).find(text + ": not a MAT file"), std::string::npos);
}

TEST(MatReader, ScaleAndOffsetTurnCountsIntoRates) {
    TempDir dir;
    const std::string path = dir.file("counts.mat");
    const std::vector<std::int16_t> counts = {100, -200, 300, 400, 500, -600}; // 3 x 2
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.add("raw", MAT_C_INT16, MAT_T_INT16, 3, 2, counts);
    }
    MatReadOptions options;
    options.fsHz = 10.0;
    options.orientation = MatOrientation::SamplesInColumns;
    options.simulinkLayout = false;
    options.scale = {0.01};            // one value for every channel
    options.offset = {1.0, -2.0, 0.5}; // one per channel
    const Recording r = readMatFile(path, options).recording;
    const Eigen::Matrix<double, 3, 2> expected =
        (Eigen::Matrix<double, 3, 2>() << 100 * 0.01 + 1.0, 400 * 0.01 + 1.0, //
         -200 * 0.01 - 2.0, 500 * 0.01 - 2.0,                                 //
         300 * 0.01 + 0.5, -600 * 0.01 + 0.5)
            .finished();
    EXPECT_EQ(r.ratesDps, expected);
    options.offset = {1.0, 2.0};
    EXPECT_EQ(readError(path, options),
              path + ": variable 'raw' 2 offset values given for 3 gyro channels");
}

TEST(MatReader, SquareMatrixNeedsAnOrientation) {
    TempDir dir;
    const std::string path = dir.file("square.mat");
    {
        MatFixture mat(path, MAT_FT_MAT5);
        mat.add("m", MAT_C_DOUBLE, MAT_T_DOUBLE, 3, 3,
                std::vector<double>{0, 1, 2, 5, 3, 4, 7, 9, 8});
    }
    EXPECT_NE(readError(path, {}).find("square 3 x 3"), std::string::npos);
    MatReadOptions options;
    options.orientation = MatOrientation::SamplesInColumns;
    options.fsHz = 1.0;
    options.simulinkLayout = false;
    const Recording r = readMatFile(path, options).recording;
    EXPECT_EQ(r.ratesDps(2, 1), 4.0); // column 2 of the file is sample 2
}

Recording sampleRecording(bool withReference) {
    Recording r;
    r.fsHz = 200.0;
    r.timeS = Recording::uniformTimeS(64, r.fsHz);
    r.ratesDps.resize(3, 64);
    for (Eigen::Index i = 0; i < r.ratesDps.size(); ++i) {
        // Values with full 53-bit mantissas, so any rounding would show.
        r.ratesDps.data()[i] =
            std::bit_cast<double>(0x3FF123456789ABCDULL + 977ULL * static_cast<std::uint64_t>(i)) -
            1.7;
    }
    if (withReference) {
        r.referenceDps = Eigen::VectorXd::LinSpaced(64, -1.0 / 3.0, 7.0 / 3.0);
    }
    r.channelNames = {"x", "y", "z"};
    return r;
}

class MatRoundTrip : public testing::TestWithParam<MatVersion> {};

TEST_P(MatRoundTrip, WriterOutputReadsBackBitExactly) {
    TempDir dir;
    const std::string path = dir.file("out.mat");
    const Recording written = sampleRecording(true);
    writeMatFile(path, written, {"vgyro", GetParam()});
    EXPECT_EQ(dir.entryCount(), 1U);

    const MatReadResult result = readMatFile(path, {});
    const Recording& read = result.recording;
    EXPECT_EQ(result.report.columnNames,
              (std::vector<std::string>{"time_s", "x_dps", "y_dps", "z_dps", "reference_dps"}));
    EXPECT_EQ(read.fsHz, written.fsHz);
    EXPECT_FALSE(result.report.fsEstimated); // from fs_hz
    EXPECT_EQ(read.channelNames, written.channelNames);
    ASSERT_EQ(read.ratesDps.rows(), 3);
    ASSERT_TRUE(read.referenceDps);
    for (Eigen::Index i = 0; i < written.ratesDps.size(); ++i) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(read.ratesDps.data()[i]),
                  std::bit_cast<std::uint64_t>(written.ratesDps.data()[i]));
    }
    EXPECT_EQ(*read.referenceDps, *written.referenceDps);
    EXPECT_EQ(read.timeS, written.timeS);
}

INSTANTIATE_TEST_SUITE_P(Mat, MatRoundTrip,
                         testing::Values(MatVersion::V5, MatVersion::V7Compressed));

TEST(MatWriter, FailedWritesLeaveNoFile) {
    TempDir dir;
    const std::string missingDir = dir.file("missing/out.mat");
    EXPECT_THROW(writeMatFile(missingDir, sampleRecording(false)), std::runtime_error);
    EXPECT_EQ(dir.entryCount(), 0U);
    std::ofstream(dir.file("plain")) << "x";
    EXPECT_THROW(writeMatFile(dir.file("plain/out.mat"), sampleRecording(false)),
                 std::runtime_error); // the parent is a file: fails even for root
    fs::remove(dir.file("plain"));

    const std::string target = dir.file("keep.mat");
    std::ofstream(target) << "old";
    Recording bad = sampleRecording(false);
    bad.ratesDps(1, 5) = std::nan("");
    EXPECT_THROW(writeMatFile(target, bad), std::invalid_argument);
    EXPECT_THROW(writeMatFile(target, sampleRecording(false), {"9bad", MatVersion::V5}),
                 std::invalid_argument);
    EXPECT_EQ(dir.entryCount(), 1U);
    std::ifstream in(target);
    std::string content;
    std::getline(in, content);
    EXPECT_EQ(content, "old");
}

TEST(MatWriter, ReadOnlyDirectoryLeavesNoTemporaryFile) {
    if (::geteuid() == 0) {
        GTEST_SKIP() << "root can write anywhere";
    }
    TempDir dir;
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(writeMatFile(dir.file("out.mat"), sampleRecording(false)), std::runtime_error);
    EXPECT_EQ(dir.entryCount(), 0U);
}

} // namespace
} // namespace vgyro
