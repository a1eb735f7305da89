// The MAT reader (structure check, then matio) on arbitrary bytes: the variable list, the
// default read and a read of each listed variable. Only MatError may leave it.

#include "core/io/mat_file.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vgyro;
    static const fuzz::InputFile file(".mat");
    const std::string& path = file.write(data, size);
    std::vector<MatVariableInfo> variables;
    try {
        variables = listMatVariables(path);
    } catch (const MatError&) {
    }
    MatReadOptions options;
    options.fsHz = 100.0;
    try {
        readMatFile(path, options);
    } catch (const MatError&) {
    }
    for (std::size_t i = 0; i < variables.size() && i < 4; ++i) {
        options.variable = variables[i].name;
        options.orientation = MatOrientation::SamplesInRows;
        try {
            readMatFile(path, options).recording.validate();
        } catch (const MatError&) {
        }
    }
    return 0;
}
