// The CSV reader on arbitrary bytes: in memory (parseCsv, detectCsvLayout) and from a file
// in small blocks (readCsvFile's two passes and carried lines). Only CsvError may leave it.

#include "core/io/csv_reader.hpp"
#include "fuzz/fuzz_input.hpp"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vgyro;
    static const fuzz::InputFile file(".csv");
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    CsvReadOptions options;
    options.fsHz = 100.0; // files without a time column read too
    try {
        detectCsvLayout(text, "fuzz.csv", options);
    } catch (const CsvError&) {
    }
    try {
        const CsvReadResult result = parseCsv(text, "fuzz.csv", options);
        result.recording.validate(); // what the reader returns is a valid recording
    } catch (const CsvError&) {
    }
    try {
        options.fileBlockBytes = 16;
        readCsvFile(file.write(data, size), options);
    } catch (const CsvError&) {
    }
    return 0;
}
