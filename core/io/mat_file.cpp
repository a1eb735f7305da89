#include "core/io/mat_file.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/mat_structure.hpp"
#include "core/io/recording_columns.hpp"
#include "core/io/text_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <matio.h>
#include <memory>
#include <mutex>
#include <sstream>

namespace vgyro {
namespace {

constexpr std::string_view kColumnsSuffix = "_columns"; // "<variable>_columns" names
constexpr const char* kFsVariable = "fs_hz";
constexpr std::string_view kMat73Header = "MATLAB 7.3 MAT-file";
constexpr std::size_t kMaxMatNameChars = 63; // MATLAB's namelengthmax

// matio reports problems through a log callback (by default to stderr); keep the last
// message so that errors can say why matio failed.
thread_local std::string lastMatioMessage;

void rememberMatioMessage(int /*level*/, char* message) {
    lastMatioMessage = message ? message : "";
}

void routeMatioLog() {
    static std::once_flag once;
    std::call_once(once, [] { Mat_LogInitFunc("vgyro", rememberMatioMessage); });
    lastMatioMessage.clear();
}

std::string matioReason() {
    return lastMatioMessage.empty() ? std::string() : " (matio: " + lastMatioMessage + ")";
}

struct MatCloser {
    void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct MatVarFreer {
    void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, MatVarFreer>;

bool hasMat73Header(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string header(kMat73Header.size(), '\0');
    in.read(header.data(), static_cast<std::streamsize>(header.size()));
    return in && header == kMat73Header;
}

MatFile openMatFile(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        throw MatError(path, "", "no such file");
    }
    checkMatStructure(path); // matio trusts the file's sizes; check them first
    routeMatioLog();
    MatFile mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat) {
        throw MatError(path, "",
                       hasMat73Header(path)
                           ? "a MATLAB v7.3 (HDF5) file, but matio was built without HDF5"
                           : "not a MAT file (v4, v5, v7 or v7.3) that matio can read" +
                                 matioReason());
    }
    return mat;
}

// Every named top-level variable's header (no data), in file order. Unnamed ones (MATLAB's
// subsystem data) cannot be asked for by name, so they are left out.
std::vector<MatVar> readVariableInfos(mat_t* mat) {
    std::vector<MatVar> infos;
    while (matvar_t* info = Mat_VarReadNextInfo(mat)) {
        MatVar owned(info);
        if (info->name && info->name[0] != '\0') {
            infos.push_back(std::move(owned));
        }
    }
    return infos;
}

std::size_t elementCount(const matvar_t& var) {
    std::size_t count = 1;
    for (int d = 0; d < var.rank; ++d) {
        count *= var.dims[d];
    }
    return count;
}

std::string className(const matvar_t& var) {
    if (var.isLogical) {
        return "logical";
    }
    switch (var.class_type) {
    case MAT_C_EMPTY:
        return "empty";
    case MAT_C_CELL:
        return "cell";
    case MAT_C_STRUCT:
        return "struct";
    case MAT_C_OBJECT:
        return "object";
    case MAT_C_CHAR:
        return "char";
    case MAT_C_SPARSE:
        return "sparse";
    case MAT_C_DOUBLE:
        return "double";
    case MAT_C_SINGLE:
        return "single";
    case MAT_C_INT8:
        return "int8";
    case MAT_C_UINT8:
        return "uint8";
    case MAT_C_INT16:
        return "int16";
    case MAT_C_UINT16:
        return "uint16";
    case MAT_C_INT32:
        return "int32";
    case MAT_C_UINT32:
        return "uint32";
    case MAT_C_INT64:
        return "int64";
    case MAT_C_UINT64:
        return "uint64";
    case MAT_C_FUNCTION:
        return "function";
    case MAT_C_OPAQUE:
        return "opaque";
    }
    return "unknown";
}

bool isNumericClass(matio_classes type) {
    return type >= MAT_C_DOUBLE && type <= MAT_C_UINT64;
}

bool isRealNumeric(const matvar_t& var) {
    return isNumericClass(var.class_type) && !var.isComplex && !var.isLogical;
}

std::string describeClass(const matvar_t& var) {
    return var.isComplex ? "complex " + className(var) : className(var);
}

std::string dimensionsText(const matvar_t& var) {
    std::string text;
    for (int d = 0; d < var.rank; ++d) {
        text += (d ? " x " : "") + std::to_string(var.dims[d]);
    }
    return text;
}

bool isScalarStruct(const matvar_t& var) {
    return var.class_type == MAT_C_STRUCT && elementCount(var) == 1;
}

// The field at a dotted path below var ("signals.values"), or nullptr. Only scalar structs
// have fields a path can name.
matvar_t* fieldAt(matvar_t* var, std::string_view path) {
    std::size_t begin = 0;
    while (var && begin <= path.size()) {
        const std::size_t dot = std::min(path.find('.', begin), path.size());
        if (!isScalarStruct(*var)) {
            return nullptr;
        }
        const std::string field(path.substr(begin, dot - begin));
        var = Mat_VarGetStructFieldByName(var, field.c_str(), 0);
        begin = dot + 1;
    }
    return var;
}

bool isSignalMatrix(const matvar_t& var);

MatRole roleOf(const matvar_t& var, const std::string& name) {
    const std::string leaf = name.substr(name.rfind('.') + 1);
    if (isSignalMatrix(var)) {
        return MatRole::Signals;
    }
    if (!isRealNumeric(var) || var.rank != 2 || (var.dims[0] != 1 && var.dims[1] != 1)) {
        return MatRole::None;
    }
    return looksLikeTimeColumn(leaf)        ? MatRole::Time
           : looksLikeReferenceColumn(leaf) ? MatRole::Reference
                                            : MatRole::None;
}

void appendInfo(const matvar_t& var, const std::string& name, std::vector<MatVariableInfo>& out) {
    out.push_back({name, describeClass(var),
                   std::vector<std::size_t>(var.dims, var.dims + var.rank), isRealNumeric(var),
                   roleOf(var, name)});
    if (!isScalarStruct(var)) {
        return;
    }
    matvar_t* structVar = const_cast<matvar_t*>(&var); // matio's getters take non-const
    char* const* fields = Mat_VarGetStructFieldnames(structVar);
    for (unsigned f = 0; f < Mat_VarGetNumberOfFields(structVar); ++f) {
        const matvar_t* field =
            fields && fields[f] ? Mat_VarGetStructFieldByName(structVar, fields[f], 0) : nullptr;
        if (field) {
            appendInfo(*field, name + "." + fields[f], out);
        }
    }
}

std::vector<MatVariableInfo> describeVariables(const std::vector<MatVar>& infos) {
    std::vector<MatVariableInfo> list;
    for (const MatVar& info : infos) {
        appendInfo(*info, info->name, list);
    }
    return list;
}

// A Simulink "Structure With Time" (time, signals.values) or a timeseries-like struct
// (Time, Data): the field paths of the time stamps and of the values.
struct StructLayout {
    std::string time;
    std::string values;
};

std::optional<StructLayout> structLayout(matvar_t* var) {
    for (const StructLayout& layout :
         {StructLayout{"time", "signals.values"}, StructLayout{"Time", "Data"}}) {
        if (fieldAt(var, layout.time) && fieldAt(var, layout.values)) {
            return layout;
        }
    }
    return std::nullopt;
}

bool isSignalMatrix(const matvar_t& var) {
    return isRealNumeric(var) && var.rank == 2 && var.dims[0] >= 2 && var.dims[1] >= 2;
}

// A struct of separate signals ({t, gyro, ref}): the name of its only signal matrix field.
std::optional<std::string> signalMatrixField(matvar_t* var) {
    if (!isScalarStruct(*var)) {
        return std::nullopt;
    }
    char* const* fields = Mat_VarGetStructFieldnames(var);
    std::optional<std::string> found;
    for (unsigned f = 0; fields && f < Mat_VarGetNumberOfFields(var); ++f) {
        const matvar_t* field =
            fields[f] ? Mat_VarGetStructFieldByName(var, fields[f], 0) : nullptr;
        if (field && isSignalMatrix(*field)) {
            if (found) {
                return std::nullopt;
            }
            found = fields[f];
        }
    }
    return found;
}

bool isCandidate(matvar_t* var) {
    return isSignalMatrix(*var) || structLayout(var).has_value() ||
           signalMatrixField(var).has_value();
}

std::string variableList(const std::vector<MatVariableInfo>& list) {
    std::string text;
    for (const MatVariableInfo& info : list) {
        text += (text.empty() ? "" : ", ") + info.name + " (" + info.className + ")";
    }
    return text.empty() ? "none" : text;
}

std::string chooseVariable(const std::string& path, const std::vector<MatVar>& infos) {
    std::vector<std::string> candidates;
    for (const MatVar& info : infos) {
        if (isCandidate(info.get())) {
            candidates.emplace_back(info->name);
        }
    }
    if (candidates.size() == 1) {
        return candidates.front();
    }
    std::string names;
    for (const std::string& name : candidates) {
        names += (names.empty() ? "" : ", ") + name;
    }
    throw MatError(path, "",
                   candidates.empty()
                       ? "no numeric matrix with at least 2 rows and 2 columns (variables: " +
                             variableList(describeVariables(infos)) + ")"
                       : "several variables could be the recording: " + names + " (choose one)");
}

const MatVar* findInfo(const std::vector<MatVar>& infos, std::string_view name) {
    const auto match = std::find_if(infos.begin(), infos.end(),
                                    [&](const MatVar& info) { return info->name == name; });
    return match == infos.end() ? nullptr : &*match;
}

template <typename T> void copyAsDouble(const matvar_t& var, Eigen::MatrixXd& out) {
    const auto* data = static_cast<const T*>(var.data);
    std::transform(data, data + out.size(), out.data(),
                   [](T value) { return static_cast<double>(value); });
}

// The numbers of a real numeric 2-D variable as a rows x cols double matrix (MATLAB and
// Eigen are both column-major).
Eigen::MatrixXd numericMatrix(const std::string& path, const std::string& name,
                              const matvar_t& var) {
    if (!isRealNumeric(var) || var.class_type == MAT_C_SPARSE) {
        throw MatError(path, name, "is " + describeClass(var) + ", expected a real numeric matrix");
    }
    if (var.rank != 2) {
        throw MatError(path, name, "is " + dimensionsText(var) + ", expected a 2-D matrix");
    }
    Eigen::MatrixXd out(static_cast<Eigen::Index>(var.dims[0]),
                        static_cast<Eigen::Index>(var.dims[1]));
    if (out.size() > 0 &&
        (!var.data || var.nbytes < elementCount(var) * static_cast<std::size_t>(var.data_size))) {
        throw MatError(path, name, "has no readable data" + matioReason());
    }
    switch (var.data_type) {
    case MAT_T_DOUBLE:
        copyAsDouble<double>(var, out);
        break;
    case MAT_T_SINGLE:
        copyAsDouble<float>(var, out);
        break;
    case MAT_T_INT8:
        copyAsDouble<std::int8_t>(var, out);
        break;
    case MAT_T_UINT8:
        copyAsDouble<std::uint8_t>(var, out);
        break;
    case MAT_T_INT16:
        copyAsDouble<std::int16_t>(var, out);
        break;
    case MAT_T_UINT16:
        copyAsDouble<std::uint16_t>(var, out);
        break;
    case MAT_T_INT32:
        copyAsDouble<std::int32_t>(var, out);
        break;
    case MAT_T_UINT32:
        copyAsDouble<std::uint32_t>(var, out);
        break;
    case MAT_T_INT64:
        copyAsDouble<std::int64_t>(var, out);
        break;
    case MAT_T_UINT64:
        copyAsDouble<std::uint64_t>(var, out);
        break;
    default:
        throw MatError(path, name, "has an unsupported storage type");
    }
    return out;
}

// The text of a char row (8-bit or UTF-16 storage; non-ASCII characters become '?').
std::optional<std::string> charText(const matvar_t& var) {
    if (var.class_type != MAT_C_CHAR || !var.data) {
        return std::nullopt;
    }
    const std::size_t count = elementCount(var);
    if ((var.data_size != 1 && var.data_size != 2) ||
        var.nbytes < count * static_cast<std::size_t>(var.data_size)) {
        return std::nullopt;
    }
    std::string text(count, '?');
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned code = var.data_size == 2 ? static_cast<const std::uint16_t*>(var.data)[i]
                                                 : static_cast<const std::uint8_t*>(var.data)[i];
        if (code < 128) {
            text[i] = static_cast<char>(code);
        }
    }
    return text;
}

MatVar readVariable(mat_t* mat, const std::string& path, const std::string& name) {
    MatVar var(Mat_VarRead(mat, name.c_str()));
    if (!var) {
        throw MatError(path, name, "cannot be read" + matioReason());
    }
    return var;
}

// The signals of the recording, one sample per row, whatever the file's layout.
struct SignalTable {
    Eigen::MatrixXd samples;        // K x C
    std::vector<std::string> names; // C names, or empty
    bool firstColumnIsTime = false; // a struct's time field
    bool samplesInRows = true;
};

bool samplesInRows(const std::string& path, const std::string& name, const Eigen::MatrixXd& m,
                   MatOrientation orientation) {
    if (orientation != MatOrientation::Auto) {
        return orientation == MatOrientation::SamplesInRows;
    }
    if (m.rows() == m.cols()) {
        throw MatError(path, name,
                       "is a square " + std::to_string(m.rows()) + " x " +
                           std::to_string(m.cols()) +
                           " matrix: say whether the samples are in rows or in columns");
    }
    return m.rows() > m.cols();
}

SignalTable matrixTable(const std::string& path, const std::string& name, Eigen::MatrixXd m,
                        MatOrientation orientation) {
    SignalTable table;
    table.samplesInRows = samplesInRows(path, name, m, orientation);
    table.samples = table.samplesInRows ? std::move(m) : Eigen::MatrixXd(m.transpose());
    return table;
}

SignalTable structTable(const std::string& path, const std::string& name, matvar_t* var,
                        const StructLayout& layout, MatOrientation orientation) {
    const std::string timeName = name + "." + layout.time;
    const std::string valuesName = name + "." + layout.values;
    const Eigen::MatrixXd timeS = numericMatrix(path, timeName, *fieldAt(var, layout.time));
    const Eigen::MatrixXd values = numericMatrix(path, valuesName, *fieldAt(var, layout.values));
    if (timeS.size() == 0) { // Simulink's "Structure" format: no time stamps
        return matrixTable(path, valuesName, values, orientation);
    }
    if (timeS.rows() != 1 && timeS.cols() != 1) {
        throw MatError(path, timeName,
                       "is " + std::to_string(timeS.rows()) + " x " + std::to_string(timeS.cols()) +
                           ", expected a vector");
    }
    SignalTable table;
    table.samplesInRows = values.rows() == timeS.size();
    if (!table.samplesInRows && values.cols() != timeS.size()) {
        throw MatError(path, valuesName,
                       "has no dimension of the " + std::to_string(timeS.size()) +
                           " time stamps in " + timeName);
    }
    const Eigen::MatrixXd signals =
        table.samplesInRows ? values : Eigen::MatrixXd(values.transpose());
    table.samples.resize(signals.rows(), signals.cols() + 1);
    table.samples << timeS.reshaped(), signals;
    table.firstColumnIsTime = true;
    return table;
}

std::vector<std::string> splitNames(const std::string& text) {
    std::vector<std::string> names;
    std::stringstream list(text);
    std::string name;
    while (std::getline(list, name, ',')) {
        names.push_back(name);
    }
    return names;
}

// Column names from "<variable>_columns", when the file has that char row.
std::vector<std::string> columnNames(mat_t* mat, const std::string& path,
                                     const std::vector<MatVar>& infos, const std::string& name,
                                     Eigen::Index columnCount) {
    const std::string namesVariable = name + std::string(kColumnsSuffix);
    if (!findInfo(infos, namesVariable)) {
        return {};
    }
    const std::optional<std::string> text = charText(*readVariable(mat, path, namesVariable));
    if (!text) {
        throw MatError(path, namesVariable, "is not a char row of comma-separated column names");
    }
    std::vector<std::string> names = splitNames(*text);
    if (static_cast<Eigen::Index>(names.size()) != columnCount) {
        throw MatError(path, namesVariable,
                       "names " + std::to_string(names.size()) + " columns, but '" + name +
                           "' has " + std::to_string(columnCount));
    }
    return names;
}

std::optional<double> fileFsHz(mat_t* mat, const std::string& path,
                               const std::vector<MatVar>& infos) {
    if (!findInfo(infos, kFsVariable)) {
        return std::nullopt;
    }
    const Eigen::MatrixXd fs =
        numericMatrix(path, kFsVariable, *readVariable(mat, path, kFsVariable));
    if (fs.size() != 1) {
        throw MatError(path, kFsVariable, "expected a scalar sample rate [Hz]");
    }
    return fs(0, 0);
}

bool strictlyIncreasing(const Eigen::VectorXd& values) {
    for (Eigen::Index k = 1; k < values.size(); ++k) {
        if (!(values[k] > values[k - 1])) {
            return false;
        }
    }
    return values.size() >= 2;
}

// Assigns the table's columns to time, reference and gyros, as ColumnResolver does for CSV.
class ColumnPicker {
public:
    ColumnPicker(const SignalTable& table, const std::string& path, const std::string& name)
        : table_(table)
        , roles_(table.names, static_cast<std::size_t>(table.samples.cols()),
                 [&path, &name](const std::string& message) {
                     throw MatError(path, name, message);
                 }) {}

    ColumnSelection pick(const MatReadOptions& options) {
        const auto byRef = [this](const ColumnRef& ref) { return find(ref); };
        ColumnSelection selection;
        selection.time = time(options);
        selection.reference = std::holds_alternative<DetectColumn>(options.referenceColumn)
                                  ? roles_.claimDetected(looksLikeReferenceColumn, "reference")
                                  : roles_.claimGiven(options.referenceColumn, "reference", byRef);
        for (const ColumnRef& ref : options.gyroColumns) {
            selection.gyros.push_back(roles_.claim(byRef(ref), "gyro"));
        }
        if (options.gyroColumns.empty()) {
            selection.gyros = roles_.unclaimed();
        }
        return selection;
    }

private:
    std::optional<std::size_t> time(const MatReadOptions& options) {
        if (!std::holds_alternative<DetectColumn>(options.timeColumn)) {
            return roles_.claimGiven(options.timeColumn, "time",
                                     [this](const ColumnRef& ref) { return find(ref); });
        }
        if (table_.firstColumnIsTime || options.simulinkLayout.value_or(false)) {
            return roles_.claim(0, "time");
        }
        if (options.simulinkLayout || !table_.names.empty()) {
            return options.simulinkLayout ? std::nullopt
                                          : roles_.claimDetected(looksLikeTimeColumn, "time");
        }
        return firstColumnLooksLikeTime() ? std::optional<std::size_t>(roles_.claim(0, "time"))
                                          : std::nullopt;
    }

    // Simulink's layout is obvious when column 1 increases strictly and no other does.
    bool firstColumnLooksLikeTime() const {
        if (!strictlyIncreasing(table_.samples.col(0))) {
            return false;
        }
        for (Eigen::Index c = 1; c < table_.samples.cols(); ++c) {
            if (strictlyIncreasing(table_.samples.col(c))) {
                return false;
            }
        }
        return true;
    }

    std::size_t find(const ColumnRef& ref) const {
        if (!ref.isByName()) {
            if (ref.index() > roles_.columnCount()) {
                roles_.fail(ref.describe() + " out of range (there are " +
                            std::to_string(roles_.columnCount()) + " columns)");
            }
            return ref.index() - 1;
        }
        const auto& names = table_.names;
        const auto match = std::find(names.begin(), names.end(), ref.name());
        if (match == names.end()) {
            roles_.fail(names.empty()
                            ? ref.describe() + " given by name, but the file names no columns"
                            : "unknown column '" + ref.name() + "'");
        }
        return static_cast<std::size_t>(match - names.begin());
    }

    const SignalTable& table_;
    ColumnRoles roles_;
};

void checkIncreasing(const std::string& path, const std::string& name, const Eigen::VectorXd& t) {
    for (Eigen::Index k = 1; k < t.size(); ++k) {
        if (!(t[k] > t[k - 1])) {
            throw MatError(path, name,
                           "time stamps not increasing: " + shortestNumberText(t[k]) + " s after " +
                               shortestNumberText(t[k - 1]) + " s (sample " +
                               std::to_string(k + 1) + ")");
        }
    }
}

Recording assembleRecording(const SignalTable& table, const ColumnSelection& selection,
                            const TimingFindings& timing) {
    Recording recording;
    recording.fsHz = timing.fsHz;
    const Eigen::Index sampleCount = table.samples.rows();
    if (selection.time) {
        recording.timeS =
            Eigen::VectorXd(table.samples.col(static_cast<Eigen::Index>(*selection.time)));
        recording.timeS.compact(timing.fsHz);
    } else {
        recording.timeS = Recording::uniformTimeS(sampleCount, timing.fsHz);
    }
    recording.ratesDps.resize(static_cast<Eigen::Index>(selection.gyros.size()), sampleCount);
    for (std::size_t i = 0; i < selection.gyros.size(); ++i) {
        const std::size_t column = selection.gyros[i];
        recording.ratesDps.row(static_cast<Eigen::Index>(i)) =
            table.samples.col(static_cast<Eigen::Index>(column)).transpose();
        recording.channelNames.push_back(
            channelNameFromColumn(table.names.empty() ? "" : table.names[column], i));
    }
    if (selection.reference) {
        recording.referenceDps = table.samples.col(static_cast<Eigen::Index>(*selection.reference));
    }
    return recording;
}

bool namedBy(const ColumnChoice& choice, const std::string& name) {
    const auto* ref = std::get_if<ColumnRef>(&choice);
    return ref && ref->isByName() && ref->name() == name;
}

// A vector beside the recording's matrix that holds its time stamps or reference: named
// like a CSV header's time or reference column ("t", "time_s", "ref"...), or named by the
// options' time or reference column.
enum class SiblingWish { No, Detected, Named };

SiblingWish siblingWish(const std::string& name, const MatReadOptions& options) {
    if (namedBy(options.timeColumn, name) || namedBy(options.referenceColumn, name)) {
        return SiblingWish::Named;
    }
    return looksLikeTimeColumn(name) || looksLikeReferenceColumn(name) ? SiblingWish::Detected
                                                                       : SiblingWish::No;
}

// Separate time and reference vectors next to the signal matrix (top-level variables, or
// fields of the same struct) become columns named after them, so the column detection and
// --time-column/--reference-column treat them as a CSV header's columns. The matrix's
// columns are named "<matrix>_<i>" then, unless the file names them.
class SiblingColumns {
public:
    SiblingColumns(const std::string& path, SignalTable& table, const std::string& matrixName)
        : path_(path)
        , table_(table)
        , matrixName_(matrixName) {}

    // A detected sibling that is no real vector of one value per sample is someone else's
    // variable ("title", "time_text") and left alone; a named one must be such a vector.
    bool fits(const matvar_t& var, SiblingWish wish) const {
        const bool vector =
            isRealNumeric(var) && var.rank == 2 && (var.dims[0] == 1 || var.dims[1] == 1);
        return wish == SiblingWish::Named ||
               (wish == SiblingWish::Detected && vector &&
                elementCount(var) == static_cast<std::size_t>(table_.samples.rows()));
    }

    void add(const std::string& name, const std::string& shownName, const matvar_t& var) {
        const Eigen::MatrixXd values = numericMatrix(path_, shownName, var);
        if (values.rows() != 1 && values.cols() != 1) {
            throw MatError(path_, shownName,
                           "is " + dimensionsText(var) +
                               ", expected a vector of time stamps or "
                               "reference rates");
        }
        if (values.size() != table_.samples.rows()) {
            throw MatError(path_, shownName,
                           "has " + std::to_string(values.size()) + " values, but '" + matrixName_ +
                               "' has " + std::to_string(table_.samples.rows()) + " samples");
        }
        if (table_.names.empty()) {
            const std::string leaf = matrixName_.substr(matrixName_.rfind('.') + 1);
            for (Eigen::Index c = 0; c < table_.samples.cols(); ++c) {
                table_.names.push_back(leaf + "_" + std::to_string(c + 1));
            }
        }
        table_.samples.conservativeResize(Eigen::NoChange, table_.samples.cols() + 1);
        table_.samples.col(table_.samples.cols() - 1) = values.reshaped();
        table_.names.push_back(name);
    }

private:
    const std::string& path_;
    SignalTable& table_;
    const std::string& matrixName_;
};

void addStructSiblings(const std::string& path, matvar_t* parent, const std::string& parentName,
                       const std::string& matrixField, const std::string& matrixName,
                       const MatReadOptions& options, SignalTable& table) {
    SiblingColumns columns(path, table, matrixName);
    char* const* fields = Mat_VarGetStructFieldnames(parent);
    for (unsigned f = 0; fields && f < Mat_VarGetNumberOfFields(parent); ++f) {
        const std::string field = fields[f] ? fields[f] : "";
        const matvar_t* var = field.empty() || field == matrixField
                                  ? nullptr
                                  : Mat_VarGetStructFieldByName(parent, fields[f], 0);
        if (var && columns.fits(*var, siblingWish(field, options))) {
            columns.add(field, parentName + "." + field, *var);
        }
    }
}

void addTopLevelSiblings(mat_t* mat, const std::string& path, const std::vector<MatVar>& infos,
                         const std::string& matrixName, const MatReadOptions& options,
                         SignalTable& table) {
    SiblingColumns columns(path, table, matrixName);
    for (const MatVar& info : infos) {
        const std::string name = info->name;
        if (name != matrixName && name != matrixName + std::string(kColumnsSuffix) &&
            columns.fits(*info, siblingWish(name, options))) { // the header has the dimensions
            columns.add(name, name, *readVariable(mat, path, name));
        }
    }
}

SignalTable signalTable(mat_t* mat, const std::string& path, const std::vector<MatVar>& infos,
                        const std::string& name, const MatReadOptions& options) {
    const MatOrientation orientation = options.orientation;
    const std::string root = name.substr(0, name.find('.'));
    if (!findInfo(infos, root)) {
        throw MatError(path, name,
                       "not found (variables: " + variableList(describeVariables(infos)) + ")");
    }
    MatVar rootVar = readVariable(mat, path, root);
    matvar_t* var =
        root == name ? rootVar.get() : fieldAt(rootVar.get(), name.substr(root.size() + 1));
    if (!var) {
        throw MatError(path, name, "not found in struct '" + root + "'");
    }
    if (const std::optional<StructLayout> layout = structLayout(var)) {
        return structTable(path, name, var, *layout, orientation);
    }
    if (const std::optional<std::string> field = signalMatrixField(var)) { // {t, gyro, ref}
        const std::string matrixName = name + "." + *field;
        matvar_t* matrix = Mat_VarGetStructFieldByName(var, field->c_str(), 0);
        SignalTable table =
            matrixTable(path, matrixName, numericMatrix(path, matrixName, *matrix), orientation);
        addStructSiblings(path, var, name, *field, matrixName, options, table);
        return table;
    }
    SignalTable table = matrixTable(path, name, numericMatrix(path, name, *var), orientation);
    table.names = columnNames(mat, path, infos, name, table.samples.cols());
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos) {
        addTopLevelSiblings(mat, path, infos, name, options, table);
    } else if (matvar_t* parent =
                   root == name.substr(0, dot)
                       ? rootVar.get()
                       : fieldAt(rootVar.get(),
                                 name.substr(root.size() + 1, dot - root.size() - 1))) {
        addStructSiblings(path, parent, name.substr(0, dot), name.substr(dot + 1), name, options,
                          table);
    }
    return table;
}

std::optional<double> givenFsHz(mat_t* mat, const std::string& path,
                                const std::vector<MatVar>& infos, const MatReadOptions& options) {
    const std::optional<double> fsHz = options.fsHz ? options.fsHz : fileFsHz(mat, path, infos);
    if (fsHz && !(std::isfinite(*fsHz) && *fsHz > 0.0)) {
        throw MatError(path, "", "sample rate must be > 0 Hz, got " + shortestNumberText(*fsHz));
    }
    return fsHz;
}

TimingFindings timingOf(const std::string& path, const std::string& name,
                        const std::optional<Eigen::VectorXd>& timeS, std::optional<double> fsHz) {
    if (!timeS) {
        if (!fsHz) {
            throw MatError(path, name, "no time column and no sample rate given (use fs)");
        }
        return TimingFindings{*fsHz};
    }
    checkIncreasing(path, name, *timeS);
    try {
        return analyseTiming(*timeS, fsHz);
    } catch (const TimingError& error) {
        throw MatError(path, name, error.what());
    }
}

MatReport reportOf(const std::string& name, const SignalTable& table,
                   const ColumnSelection& selection, const TimingFindings& timing) {
    MatReport report;
    report.variable = name;
    report.samplesInRows = table.samplesInRows;
    report.columnNames = table.names;
    report.timeColumn = oneBased(selection.time);
    report.referenceColumn = oneBased(selection.reference);
    report.gyroColumns = oneBased(selection.gyros);
    report.fsHz = timing.fsHz;
    report.fsEstimated = timing.fsEstimated;
    report.timeGaps = timing.gaps;
    report.maxTimeJitterS = timing.maxJitterS;
    return report;
}

void checkVariableName(const std::string& name) {
    const bool valid = !name.empty() && std::isalpha(static_cast<unsigned char>(name[0])) &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                           return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                       });
    if (!valid || name.size() + kColumnsSuffix.size() > kMaxMatNameChars || name == kFsVariable) {
        throw std::invalid_argument("MAT variable name '" + name +
                                    "': expected a MATLAB name (a letter, then letters, digits "
                                    "or '_'), at most " +
                                    std::to_string(kMaxMatNameChars - kColumnsSuffix.size()) +
                                    " characters, not '" + kFsVariable + "'");
    }
}

Eigen::MatrixXd sampleRows(const Recording& recording, Eigen::Index columnCount) {
    const Eigen::Index gyros = recording.ratesDps.rows();
    Eigen::MatrixXd samples(recording.sampleCount(), columnCount);
    samples.col(0) = recording.timeS.values();
    samples.middleCols(1, gyros) = recording.ratesDps.transpose();
    if (recording.referenceDps) {
        samples.col(gyros + 1) = *recording.referenceDps;
    }
    return samples;
}

void writeVariable(mat_t* mat, const std::string& path, const std::string& name,
                   matio_classes classType, matio_types dataType, std::size_t rows,
                   std::size_t cols, const void* data, matio_compression compression) {
    std::size_t dims[2] = {rows, cols};
    // MAT_F_DONT_COPY_DATA: matio only reads the buffer, so dropping const is safe.
    const MatVar var(Mat_VarCreate(name.c_str(), classType, dataType, 2, dims,
                                   const_cast<void*>(data), MAT_F_DONT_COPY_DATA));
    if (!var || Mat_VarWrite(mat, var.get(), compression) != 0) {
        throw MatError(path, name, "cannot be written" + matioReason());
    }
}

} // namespace

MatError::MatError(std::string file, std::string variable, const std::string& message)
    : std::runtime_error(file + ": " + (variable.empty() ? "" : "variable '" + variable + "' ") +
                         message)
    , file_(std::move(file))
    , variable_(std::move(variable)) {}

std::vector<MatVariableInfo> listMatVariables(const std::string& path) {
    const MatFile mat = openMatFile(path);
    return describeVariables(readVariableInfos(mat.get()));
}

MatReadResult readMatFile(const std::string& path, const MatReadOptions& options) {
    const MatFile mat = openMatFile(path);
    const std::vector<MatVar> infos = readVariableInfos(mat.get());
    const std::string name = options.variable ? *options.variable : chooseVariable(path, infos);
    const std::optional<double> fsHz = givenFsHz(mat.get(), path, infos, options);
    const SignalTable table = signalTable(mat.get(), path, infos, name, options);
    if (table.samples.rows() == 0 || table.samples.cols() == 0) {
        throw MatError(path, name,
                       "has no samples (" + std::to_string(table.samples.rows()) + " samples of " +
                           std::to_string(table.samples.cols()) + " signals)");
    }
    const ColumnSelection selection = ColumnPicker(table, path, name).pick(options);
    if (const auto problem =
            calibrationProblem(options.scale, options.offset, selection.gyros.size())) {
        throw MatError(path, name, *problem);
    }
    const std::optional<Eigen::VectorXd> timeS =
        selection.time ? std::optional<Eigen::VectorXd>(
                             table.samples.col(static_cast<Eigen::Index>(*selection.time)))
                       : std::nullopt;
    const TimingFindings timing = timingOf(path, name, timeS, fsHz);

    MatReadResult result{assembleRecording(table, selection, timing),
                         reportOf(name, table, selection, timing)};
    applyCalibration(result.recording.ratesDps, options.scale, options.offset);
    result.recording.provenance = "mat:" + path + ":" + name;
    try {
        result.recording.validate();
    } catch (const std::invalid_argument& error) {
        throw MatError(path, name, error.what());
    }
    return result;
}

void writeMatFile(const std::string& path, const Recording& recording,
                  const MatWriteOptions& options) {
    recording.validate();
    checkVariableName(options.variable);
    const std::vector<std::string> names = recordingColumnNames(recording);
    const Eigen::MatrixXd samples = sampleRows(recording, static_cast<Eigen::Index>(names.size()));
    std::string namesText;
    for (const std::string& name : names) {
        namesText += (namesText.empty() ? "" : ",") + name;
    }
    const matio_compression compression =
        options.version == MatVersion::V7Compressed ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;

    // matio writes by path: it writes the temporary file, which commit() then renames.
    AtomicFileWriter file(path);
    routeMatioLog();
    MatFile mat(Mat_CreateVer(file.temporaryPath().c_str(), nullptr, MAT_FT_MAT5));
    if (!mat) {
        throw MatError(file.temporaryPath(), "", "cannot create a MAT file" + matioReason());
    }
    writeVariable(mat.get(), path, options.variable, MAT_C_DOUBLE, MAT_T_DOUBLE,
                  static_cast<std::size_t>(samples.rows()),
                  static_cast<std::size_t>(samples.cols()), samples.data(), compression);
    writeVariable(mat.get(), path, options.variable + std::string(kColumnsSuffix), MAT_C_CHAR,
                  MAT_T_UINT8, 1, namesText.size(), namesText.data(), compression);
    writeVariable(mat.get(), path, kFsVariable, MAT_C_DOUBLE, MAT_T_DOUBLE, 1, 1, &recording.fsHz,
                  compression);
    if (Mat_Close(mat.release()) != 0) {
        throw MatError(file.temporaryPath(), "", "cannot finish the MAT file" + matioReason());
    }
    file.commit();
}

} // namespace vgyro
