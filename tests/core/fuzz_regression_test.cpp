// Every input a fuzz target ever crashed on (fuzz/corpus/<target>/regression-*), fed
// through the real reader the way the target feeds it: each must now end in the reader's
// own error, never a crash, an assertion or another exception.

#include "core/io/csv_reader.hpp"
#include "core/io/mat_file.hpp"

#include <filesystem>
#include <gtest/gtest.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

// fuzz/corpus/<target>/regression-<kind>*, sorted.
std::vector<std::string> regressionInputs(const std::string& target, const std::string& kind) {
    std::vector<std::string> paths;
    for (const auto& entry : fs::directory_iterator(fs::path(VGYRO_FUZZ_CORPUS) / target)) {
        if (entry.path().filename().string().starts_with("regression-" + kind)) {
            paths.push_back(entry.path().string());
        }
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

// regression-empty-signals*: a variable with no samples reached a column read.
TEST(FuzzRegression, MatInputsWithEmptySignalsEndInAMatError) {
    const std::vector<std::string> inputs = regressionInputs("mat_reader", "empty-signals");
    ASSERT_FALSE(inputs.empty());
    for (const std::string& path : inputs) {
        SCOPED_TRACE(path);
        std::vector<MatVariableInfo> variables;
        try {
            variables = listMatVariables(path);
        } catch (const MatError&) {
        }
        try {
            readMatFile(path, {});
        } catch (const MatError&) {
        }
        // Each input crashed on a variable with no samples (a dimension of 0).
        std::size_t emptyVariables = 0;
        for (const MatVariableInfo& variable : variables) {
            MatReadOptions options;
            options.variable = variable.name;
            options.orientation = MatOrientation::SamplesInRows;
            options.fsHz = 100.0;
            const bool empty = variable.isRealNumeric && variable.dimensions.size() == 2 &&
                               (variable.dimensions[0] == 0 || variable.dimensions[1] == 0);
            emptyVariables += empty ? 1 : 0;
            try {
                readMatFile(path, options).recording.validate();
                EXPECT_FALSE(empty) << variable.name << " read without samples";
            } catch (const MatError& error) {
                if (empty) {
                    EXPECT_NE(std::string(error.what()).find("has no samples"), std::string::npos)
                        << error.what();
                }
            }
        }
        EXPECT_GE(emptyVariables, 1u);
    }
}

// regression-v4-sparse-rows: a 26-byte v4 sparse matrix claiming 536871424 rows made
// matio allocate gigabytes.
TEST(FuzzRegression, AV4SparseMatrixIsAMatError) {
    const std::vector<std::string> inputs = regressionInputs("mat_reader", "v4-sparse");
    ASSERT_EQ(inputs.size(), 1u);
    try {
        listMatVariables(inputs.front());
        FAIL() << "no error";
    } catch (const MatError& error) {
        EXPECT_NE(std::string(error.what()).find("is a v4 sparse matrix"), std::string::npos)
            << error.what();
    }
    EXPECT_THROW(readMatFile(inputs.front(), {}), MatError);
}

// regression-struct-long-name-length: a struct whose field name length was a long (not a
// small) element; matio reads it as small, found its field names elsewhere and allocated
// 8 GB.
TEST(FuzzRegression, AStructFieldNameLengthMustBeASmallElement) {
    const std::vector<std::string> inputs = regressionInputs("mat_reader", "struct-long");
    ASSERT_EQ(inputs.size(), 1u);
    try {
        listMatVariables(inputs.front());
        FAIL() << "no error";
    } catch (const MatError& error) {
        EXPECT_EQ(std::string(error.what()),
                  inputs.front() + ": variable 'rec' damaged: its field name length is not one "
                                   "small miINT32 element");
    }
}

} // namespace
} // namespace vgyro
