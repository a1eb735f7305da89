// Damaged and hostile MAT files: every one must give a MatError naming the file (and the
// variable when it can be known), never a crash, a huge allocation or zeros for missing
// data. The files are written byte by byte from the MAT-file format's description
// (MathWorks, "MAT-File Format", level 5 and level 4), independently of the reader.

#include "core/io/mat_file.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <unistd.h>

namespace vgyro {
namespace {

namespace fs = std::filesystem;

// MAT v5 data types and array classes used below.
constexpr std::uint32_t miINT8 = 1, miUINT8 = 2, miUINT16 = 4, miINT32 = 5, miUINT32 = 6,
                        miDOUBLE = 9, miMATRIX = 14;
constexpr std::uint32_t mxCELL = 1, mxSTRUCT = 2, mxCHAR = 4, mxDOUBLE = 6;

template <typename T> std::string raw(const std::vector<T>& values) {
    return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

std::string tag(std::uint32_t type, std::uint32_t bytes) {
    return raw<std::uint32_t>({type, bytes});
}

// A sub-element: tag, data, zero padding to 8 bytes.
std::string element(std::uint32_t type, const std::string& data) {
    return tag(type, static_cast<std::uint32_t>(data.size())) + data +
           std::string((8 - data.size() % 8) % 8, '\0');
}

// A miMATRIX element: array flags, dimensions, name, then the class's content.
std::string matrix(std::uint32_t arrayClass, const std::vector<std::int32_t>& dims,
                   const std::string& name, const std::string& content) {
    const std::string body = element(miUINT32, raw<std::uint32_t>({arrayClass, 0})) +
                             element(miINT32, raw(dims)) + element(miINT8, name) + content;
    return tag(miMATRIX, static_cast<std::uint32_t>(body.size())) + body;
}

std::string doubles(const std::vector<double>& values) {
    return element(miDOUBLE, raw(values));
}

// The 128-byte header of a little-endian v5 file.
std::string v5Header() {
    std::string text = "MATLAB 5.0 MAT-file, written by vgyro's damage test";
    text.resize(116, ' ');
    return text + std::string(8, '\0') + raw<std::uint16_t>({0x0100}) + "IM";
}

// Samples in rows: time 0, 0.01, 0.02, 0.03 [s] and two gyros oscillating.
std::string recordingMatrix(const std::string& name) {
    return matrix(mxDOUBLE, {4, 3}, name,
                  doubles({0.0, 0.01, 0.02, 0.03, 1.0, 2.0, 1.0, 2.0, 3.0, 1.0, 3.0, 1.0}));
}

std::string fsMatrix() {
    return matrix(mxDOUBLE, {1, 1}, "fs_hz", doubles({100.0}));
}

class MatDamage : public testing::Test {
protected:
    std::string write(const std::string& bytes, const std::string& name = "damaged.mat") {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }

    // readMatFile's error (and listMatVariables' for the same file), or "no error".
    std::string errorOf(const std::string& path, const MatReadOptions& options = {}) {
        std::string listError = "no error";
        try {
            listMatVariables(path);
        } catch (const MatError& error) {
            listError = error.what();
        }
        try {
            readMatFile(path, options);
        } catch (const MatError& error) {
            return error.what();
        }
        return listError;
    }

    ~MatDamage() override { fs::remove_all(dir_); }

    fs::path dir_ =
        fs::temp_directory_path() / ("vgyro_mat_damage_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    bool created_ = fs::create_directories(dir_);
};

TEST_F(MatDamage, TheHandWrittenFileReads) {
    const MatReadResult result = readMatFile(write(v5Header() + recordingMatrix("x")), {});
    ASSERT_EQ(result.recording.ratesDps.cols(), 4);
    EXPECT_EQ(result.recording.ratesDps(0, 1), 2.0);
    EXPECT_EQ(result.recording.ratesDps(1, 1), 1.0);
    EXPECT_EQ(result.recording.timeS[3], 0.03);
}

// The byte offsets where a top-level variable starts or the file ends: a file cut there
// is a shorter valid file.
std::set<std::size_t> variableBoundaries(const std::string& bytes) {
    std::set<std::size_t> boundaries{0, 128};
    for (std::size_t offset = 128; offset + 8 <= bytes.size();) {
        std::uint32_t size = 0;
        std::memcpy(&size, bytes.data() + offset + 4, 4);
        offset += 8 + size;
        boundaries.insert(offset);
    }
    return boundaries;
}

TEST_F(MatDamage, AFileCutAnywhereIsAnError) {
    const std::string bytes = v5Header() + recordingMatrix("x") + fsMatrix();
    const std::set<std::size_t> boundaries = variableBoundaries(bytes);
    for (std::size_t length = 1; length < bytes.size(); ++length) {
        if (!boundaries.contains(length)) {
            // Shorter than "MATLAB ", the file cannot be told from other bytes.
            const std::string message = errorOf(write(bytes.substr(0, length)));
            EXPECT_NE(message.find(length < 7 ? "not a MAT file" : "truncated"), std::string::npos)
                << length << ": " << message;
        }
    }
    const std::string path = write(bytes.substr(0, bytes.size() - 8));
    EXPECT_EQ(errorOf(path), path + ": variable 'fs_hz' truncated: needs " +
                                 std::to_string(bytes.size()) + " bytes, the file has " +
                                 std::to_string(bytes.size() - 8));
}

TEST_F(MatDamage, ACompressedFileCutAnywhereIsAnError) {
    Recording recording;
    recording.fsHz = 100.0;
    recording.timeS = Recording::uniformTimeS(200, recording.fsHz);
    recording.ratesDps = Eigen::MatrixXd::Constant(3, 200, 7.8);
    recording.channelNames = {"g1", "g2", "g3"};
    const std::string whole = (dir_ / "whole.mat").string();
    writeMatFile(whole, recording, {"rec", MatVersion::V7Compressed});
    std::string bytes(fs::file_size(whole), '\0');
    std::ifstream(whole, std::ios::binary)
        .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    const std::set<std::size_t> boundaries = variableBoundaries(bytes);
    for (std::size_t length = 129; length < bytes.size(); length += 7) {
        if (!boundaries.contains(length)) {
            const std::string message = errorOf(write(bytes.substr(0, length)));
            EXPECT_NE(message.find("truncated"), std::string::npos) << length << ": " << message;
        }
    }
}

TEST_F(MatDamage, ANameElementOfAnotherTypeIsAnError) {
    std::string bytes = v5Header() + recordingMatrix("x");
    // Offset of the name's type: header, matrix tag, array flags (16), dimensions (16).
    constexpr std::size_t kNameType = 128 + 8 + 16 + 16;
    ASSERT_EQ(bytes[kNameType], static_cast<char>(miINT8));
    bytes[kNameType] = static_cast<char>(miUINT8);
    const std::string path = write(bytes);
    EXPECT_EQ(errorOf(path), path + ": damaged: its name is not miINT8 text");
}

TEST_F(MatDamage, EveryOneByteChangeGivesAResultOrAMatError) {
    const std::string bytes = v5Header() + recordingMatrix("x") +
                              matrix(mxCHAR, {1, 4}, "x_columns", element(miUINT8, "t,g1")) +
                              fsMatrix();
    for (std::size_t at = 116; at < bytes.size(); ++at) {
        for (const int value : {0x00, 0x0E, 0xFF}) {
            std::string changed = bytes;
            changed[at] = static_cast<char>(value);
            errorOf(write(changed)); // only MatError may leave it
        }
    }
}

TEST_F(MatDamage, CharDimensionsBeyondItsDataAreAnError) {
    const std::string path =
        write(v5Header() + recordingMatrix("x") +
              matrix(mxCHAR, {1, 1000}, "x_columns", element(miUINT16, std::string(10, 'a'))));
    EXPECT_EQ(errorOf(path), path + ": variable 'x_columns' truncated: its 1000 elements need "
                                    "2000 bytes, its data has 10");
}

TEST_F(MatDamage, HugeCellDimensionsInASmallFileAreAnError) {
    const std::string path = write(v5Header() + matrix(mxCELL, {100000, 100000}, "c",
                                                       matrix(mxDOUBLE, {1, 1}, "", doubles({1}))));
    const std::string message = errorOf(path);
    EXPECT_EQ(message.find(path + ": variable 'c' damaged: 10000000000 elements need at least "
                                  "10000000000 x 8 bytes"),
              0u)
        << message;
}

TEST_F(MatDamage, AStructWithFieldNameLengthZeroIsAnError) {
    const std::string content = tag(miINT32 | (4u << 16), 0) + element(miINT8, std::string(8, 'f'));
    const std::string path = write(v5Header() + matrix(mxSTRUCT, {1, 1}, "s", content));
    EXPECT_EQ(errorOf(path), path + ": variable 's' damaged: field names of 8 bytes are not a "
                                    "whole number of 0-byte names");
}

TEST_F(MatDamage, CellsNestedTooDeeplyAreAnError) {
    std::string nested = matrix(mxDOUBLE, {1, 1}, "", doubles({1}));
    for (int level = 0; level < 40; ++level) {
        nested = matrix(mxCELL, {1, 1}, level == 39 ? "deep" : "", nested);
    }
    const std::string path = write(v5Header() + nested);
    const std::string message = errorOf(path);
    EXPECT_NE(message.find("nested deeper than 32 levels"), std::string::npos) << message;
}

TEST_F(MatDamage, AnEmptyVariableElementIsAnError) {
    // matio would take the next variable's bytes for this one's header.
    const std::string path = write(v5Header() + tag(miMATRIX, 0) + recordingMatrix("x"));
    EXPECT_EQ(errorOf(path), path + ": damaged at byte 128: an empty variable element");
}

TEST_F(MatDamage, ATruncatedV4FileIsAnError) {
    // Level 4: type 0 (little-endian doubles, full matrix), 2 x 2, real, name "x\0".
    const std::string bytes = raw<std::int32_t>({0, 2, 2, 0, 2}) + std::string("x\0", 2) +
                              raw<double>({0.0, 0.01, 1.0, 2.0});
    const std::string path = write(bytes.substr(0, bytes.size() - 8));
    EXPECT_EQ(errorOf(path), path + ": variable 'x' truncated: needs 54 bytes, the file has 46");
}

} // namespace
} // namespace vgyro
