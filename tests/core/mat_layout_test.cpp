// A recording saved as separate variables ({t, gyro, ref}) or as a struct with such
// fields reads as one recording with its time and reference. Fixtures are written with
// matio directly; the expected values are the ones written.

#include "core/io/mat_file.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kSamples = 20;
constexpr double kFsHz = 50.0;

std::vector<double> timeS() {
    std::vector<double> t(kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) {
        t[k] = 10.0 + static_cast<double>(k) / kFsHz; // starts at 10 s: not a default axis
    }
    return t;
}

// K x 3 gyro rates, column-major: gyro i at sample k is 100 i + k.
std::vector<double> gyroRates() {
    std::vector<double> rates;
    for (int i = 1; i <= 3; ++i) {
        for (std::size_t k = 0; k < kSamples; ++k) {
            rates.push_back(100.0 * i + static_cast<double>(k % 3));
        }
    }
    return rates;
}

std::vector<double> referenceDps() {
    return std::vector<double>(kSamples, 7.5);
}

matvar_t* doubles(const std::string& name, std::size_t rows, std::size_t cols,
                  std::vector<double>& data) {
    std::size_t dims[2] = {rows, cols};
    return Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
}

class MatLayout : public testing::Test {
protected:
    ~MatLayout() override { fs::remove(path_); }

    void write(const std::vector<matvar_t*>& variables) {
        mat_t* mat = Mat_CreateVer(path_.c_str(), nullptr, MAT_FT_MAT5);
        ASSERT_NE(mat, nullptr);
        for (matvar_t* var : variables) {
            ASSERT_NE(var, nullptr);
            EXPECT_EQ(Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB), 0);
            Mat_VarFree(var);
        }
        Mat_Close(mat);
    }

    void expectRecording(const MatReadResult& result, bool withReference = true) {
        const Recording& recording = result.recording;
        ASSERT_EQ(recording.gyroCount(), 3);
        ASSERT_EQ(recording.sampleCount(), static_cast<Eigen::Index>(kSamples));
        EXPECT_EQ(recording.timeS[0], 10.0);
        EXPECT_EQ(recording.timeS[19], timeS()[19]);
        EXPECT_NEAR(recording.fsHz, kFsHz, 1e-9);
        EXPECT_EQ(recording.ratesDps(2, 4), 301.0); // gyro 3, sample 5: 300 + 4 % 3
        ASSERT_EQ(recording.referenceDps.has_value(), withReference);
        if (withReference) {
            EXPECT_EQ((*recording.referenceDps)[3], 7.5);
        }
    }

    std::vector<double> t_ = timeS();
    std::vector<double> gyro_ = gyroRates();
    std::vector<double> ref_ = referenceDps();
    std::string path_ =
        (fs::temp_directory_path() / ("vgyro_mat_layout_" + std::to_string(::getpid()) + ".mat"))
            .string();
};

TEST_F(MatLayout, SeparateVariablesReadAsOneRecording) {
    write({doubles("t", kSamples, 1, t_), doubles("gyro", kSamples, 3, gyro_),
           doubles("ref", 1, kSamples, ref_)});
    const MatReadResult result = readMatFile(path_, {});
    expectRecording(result);
    EXPECT_EQ(result.report.variable, "gyro");
    EXPECT_EQ(result.report.columnNames,
              (std::vector<std::string>{"gyro_1", "gyro_2", "gyro_3", "t", "ref"}));
    EXPECT_EQ(result.report.timeColumn, 4u);
    EXPECT_EQ(result.report.referenceColumn, 5u);
}

TEST_F(MatLayout, AStructOfSignalsReadsAsOneRecording) {
    std::size_t dims[2] = {1, 1};
    const char* fields[] = {"time_s", "gyro", "reference"};
    matvar_t* rec = Mat_VarCreateStruct("rec", 2, dims, fields, 3);
    Mat_VarSetStructFieldByName(rec, "time_s", 0, doubles("time_s", kSamples, 1, t_));
    Mat_VarSetStructFieldByName(rec, "gyro", 0, doubles("gyro", kSamples, 3, gyro_));
    Mat_VarSetStructFieldByName(rec, "reference", 0, doubles("reference", kSamples, 1, ref_));
    write({rec});
    expectRecording(readMatFile(path_, {}));
    const std::vector<MatVariableInfo> list = listMatVariables(path_);
    ASSERT_EQ(list.size(), 4u);
    EXPECT_EQ(list[1].name, "rec.time_s");
    EXPECT_EQ(list[1].role, MatRole::Time);
    EXPECT_EQ(list[2].role, MatRole::Signals);
    EXPECT_EQ(list[3].role, MatRole::Reference);
}

TEST_F(MatLayout, TimeAndReferenceNamedByTheOptions) {
    write({doubles("stamp", kSamples, 1, t_), doubles("gyro", kSamples, 3, gyro_),
           doubles("truth", kSamples, 1, ref_)});
    MatReadOptions options;
    options.timeColumn = ColumnRef::byName("stamp");
    options.referenceColumn = ColumnRef::byName("truth");
    expectRecording(readMatFile(path_, options));
}

TEST_F(MatLayout, OtherVariablesNamedLikeTimeAreLeftAlone) {
    const std::string text = "time of the test";
    std::size_t dims[2] = {1, text.size()};
    std::vector<double> shortTime(5, 1.0);
    write({doubles("t", kSamples, 1, t_), doubles("gyro", kSamples, 3, gyro_),
           Mat_VarCreate("time_text", MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                         const_cast<char*>(text.data()), 0),
           doubles("t_short", 5, 1, shortTime)});
    expectRecording(readMatFile(path_, {}), false);
}

TEST_F(MatLayout, ANamedVectorOfAnotherLengthIsAnError) {
    std::vector<double> shortTime(5, 1.0);
    write({doubles("stamp", 5, 1, shortTime), doubles("gyro", kSamples, 3, gyro_)});
    MatReadOptions options;
    options.timeColumn = ColumnRef::byName("stamp");
    try {
        readMatFile(path_, options);
        FAIL() << "no error";
    } catch (const MatError& error) {
        EXPECT_EQ(std::string(error.what()),
                  path_ + ": variable 'stamp' has 5 values, but 'gyro' has 20 samples");
    }
}

} // namespace
} // namespace vgyro
