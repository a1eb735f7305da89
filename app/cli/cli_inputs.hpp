#pragma once
// Turning command-line options into the core's inputs: recordings, array models, filter
// options, reference signals and spans.

#include "app/cli/arguments.hpp"
#include "core/analysis/statistics.hpp"
#include "core/filters/filter_options.hpp"
#include "core/io/noise_header.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vgyro::cli {

// "# key=value" lines at the top of a recording file (vgyro writes its noise parameters
// there), keyed by name.
using HeaderParameters = HeaderParameters;

// Header comment lines that store an array's noise parameters, read back by arrayModel.
std::vector<std::string> arrayHeaderLines(const GyroArrayModel& array);

std::vector<OptionSpec> inputOptionSpecs();  // how to read a data file
std::vector<OptionSpec> arrayOptionSpecs();  // --arw, --rrw, --corr
std::vector<OptionSpec> filterOptionSpecs(); // initial state, P0, fast path
std::vector<OptionSpec> referenceOptionSpecs();

struct LoadedRecording {
    Recording recording;
    HeaderParameters header;
    std::vector<std::string> warnings;
    std::vector<std::string> notes; // what --skip-bad-lines found
};
// A .mat file (any case) is read with readMatFile, anything else as CSV; both honour the
// column, --fs, --scale and --offset options, the CSV options are refused for .mat files
// and the .mat ones for CSV. A CSV file above 50 MB shows its progress when stderr is a
// terminal.
LoadedRecording loadRecording(const std::string& path, const Arguments& args);
// The notes and warnings of loadRecording, on stderr.
void printLoadMessages(const std::string& path, const LoadedRecording& loaded);
bool hasMatExtension(const std::string& path);

// Noise parameters from --arw/--rrw/--corr, else from the file's header; one value for
// all gyros or one per gyro.
GyroArrayModel arrayModel(const Arguments& args, int gyroCount, double fsHz,
                          const HeaderParameters& header);

FilterOptions filterOptions(const Arguments& args);
ReferenceSignal referenceSignal(const Arguments& args, const Recording& recording);
std::optional<SampleSpan> sampleSpan(const Arguments& args, const Recording& recording);

// Throws std::invalid_argument when output (what: "-o", "--curves"...) names one of the
// inputs: writing it would replace the data being read. Every command checks its outputs
// with this before it reads anything.
void refuseOverwritingInput(const std::string& output, const std::string& what,
                            const std::vector<std::string>& inputs);
// The value of an output option, checked with refuseOverwritingInput.
std::optional<std::string> outputPath(const Arguments& args, const std::string& option,
                                      const std::vector<std::string>& inputs);

std::vector<OptionSpec> join(std::initializer_list<std::vector<OptionSpec>> groups);

} // namespace vgyro::cli
