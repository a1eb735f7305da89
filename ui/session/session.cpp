#include "ui/session/session.hpp"

#include "core/model/recording.hpp"
#include "core/pipeline/live_computation.hpp"
#include "ui/json/json_array.hpp"
#include "ui/json/json_fields.hpp"
#include "ui/panels/adaptive_limits.hpp"
#include "ui/source/mapping_json.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cmath>

namespace vgyro::ui {

namespace {

QJsonObject originToJson(const SourceOrigin& origin, const QString& sessionDirectory) {
    QJsonObject json;
    if (origin.kind == SourceOrigin::Kind::File) {
        json[QStringLiteral("kind")] = QStringLiteral("file");
        json[QStringLiteral("path")] = QFileInfo(origin.filePath).absoluteFilePath();
        json[QStringLiteral("relative_path")] =
            QDir(sessionDirectory).relativeFilePath(origin.filePath);
        if (origin.mapping) {
            json[QStringLiteral("mapping")] = columnMappingToJsonObject(*origin.mapping);
        }
    } else {
        json[QStringLiteral("kind")] = QStringLiteral("simulation");
        json[QStringLiteral("scenario")] = origin.scenarioName;
        json[QStringLiteral("seed")] = static_cast<double>(origin.seed);
    }
    return json;
}

SourceOrigin originFromJson(const JsonFields& json, const QString& sessionDirectory) {
    SourceOrigin origin;
    const QString kind = json.text(QStringLiteral("kind"));
    if (kind == QLatin1String("file")) {
        origin.kind = SourceOrigin::Kind::File;
        origin.filePath = json.text(QStringLiteral("path"));
        if (!QFileInfo::exists(origin.filePath) && json.has(QStringLiteral("relative_path"))) {
            const QString relative =
                QDir(sessionDirectory).filePath(json.text(QStringLiteral("relative_path")));
            if (QFileInfo::exists(relative)) {
                origin.filePath = QDir::cleanPath(relative);
            }
        }
        // Sessions from before the column-mapping dialog have none: the file is detected.
        if (json.has(QStringLiteral("mapping"))) {
            origin.mapping = columnMappingFromJson(json.object(QStringLiteral("mapping")));
        }
    } else if (kind == QLatin1String("simulation")) {
        origin.kind = SourceOrigin::Kind::Simulation;
        origin.scenarioName = json.text(QStringLiteral("scenario"));
        const double seed = json.number(QStringLiteral("seed"));
        if (seed < 0 || seed != std::floor(seed) || seed > 9.007199254740992e15) {
            json.fail(QStringLiteral("seed"), QStringLiteral("a whole number >= 0"));
        }
        origin.seed = static_cast<std::uint64_t>(seed);
    } else {
        json.fail(QStringLiteral("kind"), QStringLiteral("\"file\" or \"simulation\""));
    }
    return origin;
}

QJsonObject arrayToJson(const ArrayParameters& array) {
    QJsonObject json;
    json[QStringLiteral("arw_deg_per_sqrt_h")] = jsonArray(array.arwDegPerSqrtHour);
    json[QStringLiteral("rrw_deg_per_h_per_sqrt_h")] = jsonArray(array.rrwDegPerHourPerSqrtHour);
    if (array.equalCorrelation) {
        json[QStringLiteral("equal_correlation")] = *array.equalCorrelation;
    }
    if (array.correlationMatrix) {
        const Eigen::MatrixXd& c = *array.correlationMatrix;
        json[QStringLiteral("correlation_matrix")] =
            jsonArray(std::vector<double>(c.data(), c.data() + c.size()));
    }
    json[QStringLiteral("initial_state")] = array.options.initialState == InitialStateMode::Zero
                                                ? QStringLiteral("zero")
                                                : QStringLiteral("first");
    json[QStringLiteral("p0_bias_dps2")] = array.options.initialBiasVarianceDps2;
    json[QStringLiteral("p0_rate_dps2")] = array.options.initialRateVarianceDps2;
    return json;
}

ArrayParameters arrayFromJson(const JsonFields& json) {
    ArrayParameters array;
    array.arwDegPerSqrtHour = json.numberList(QStringLiteral("arw_deg_per_sqrt_h"));
    array.rrwDegPerHourPerSqrtHour = json.numberList(QStringLiteral("rrw_deg_per_h_per_sqrt_h"));
    if (array.arwDegPerSqrtHour.size() != array.rrwDegPerHourPerSqrtHour.size()) {
        json.fail(QStringLiteral("rrw_deg_per_h_per_sqrt_h"),
                  QStringLiteral("one value per gyro, as many as arw_deg_per_sqrt_h"));
    }
    if (json.has(QStringLiteral("equal_correlation"))) {
        array.equalCorrelation = json.number(QStringLiteral("equal_correlation"));
    }
    if (json.has(QStringLiteral("correlation_matrix"))) {
        const std::vector<double> c = json.numberList(QStringLiteral("correlation_matrix"));
        const auto n = static_cast<Eigen::Index>(array.arwDegPerSqrtHour.size());
        if (static_cast<Eigen::Index>(c.size()) != n * n) {
            json.fail(QStringLiteral("correlation_matrix"),
                      QStringLiteral("%1 numbers (N x N)").arg(n * n));
        }
        array.correlationMatrix = Eigen::Map<const Eigen::MatrixXd>(c.data(), n, n);
    }
    const QString initial = json.text(QStringLiteral("initial_state"));
    if (initial != QLatin1String("zero") && initial != QLatin1String("first")) {
        json.fail(QStringLiteral("initial_state"), QStringLiteral("\"zero\" or \"first\""));
    }
    array.options.initialState =
        initial == QLatin1String("zero") ? InitialStateMode::Zero : InitialStateMode::FirstSample;
    array.options.initialBiasVarianceDps2 = json.number(QStringLiteral("p0_bias_dps2"));
    array.options.initialRateVarianceDps2 = json.number(QStringLiteral("p0_rate_dps2"));
    return array;
}

// The names the session file gives the live panel's choices.
const std::vector<std::pair<QString, LiveMode>>& liveModeNames() {
    static const std::vector<std::pair<QString, LiveMode>> names = {
        {QStringLiteral("serial"), LiveMode::Serial}, {QStringLiteral("replay"), LiveMode::Replay}};
    return names;
}
const std::vector<std::pair<QString, QSerialPort::DataBits>>& dataBitsNames() {
    static const std::vector<std::pair<QString, QSerialPort::DataBits>> names = {
        {QStringLiteral("8"), QSerialPort::Data8},
        {QStringLiteral("7"), QSerialPort::Data7},
        {QStringLiteral("6"), QSerialPort::Data6},
        {QStringLiteral("5"), QSerialPort::Data5}};
    return names;
}
const std::vector<std::pair<QString, QSerialPort::Parity>>& parityNames() {
    static const std::vector<std::pair<QString, QSerialPort::Parity>> names = {
        {QStringLiteral("none"), QSerialPort::NoParity},
        {QStringLiteral("even"), QSerialPort::EvenParity},
        {QStringLiteral("odd"), QSerialPort::OddParity},
        {QStringLiteral("space"), QSerialPort::SpaceParity},
        {QStringLiteral("mark"), QSerialPort::MarkParity}};
    return names;
}
const std::vector<std::pair<QString, QSerialPort::StopBits>>& stopBitsNames() {
    static const std::vector<std::pair<QString, QSerialPort::StopBits>> names = {
        {QStringLiteral("1"), QSerialPort::OneStop},
        {QStringLiteral("1.5"), QSerialPort::OneAndHalfStop},
        {QStringLiteral("2"), QSerialPort::TwoStop}};
    return names;
}
const std::vector<std::pair<QString, QSerialPort::FlowControl>>& flowControlNames() {
    static const std::vector<std::pair<QString, QSerialPort::FlowControl>> names = {
        {QStringLiteral("none"), QSerialPort::NoFlowControl},
        {QStringLiteral("hardware"), QSerialPort::HardwareControl},
        {QStringLiteral("software"), QSerialPort::SoftwareControl}};
    return names;
}

template <typename Value>
QString nameOf(const std::vector<std::pair<QString, Value>>& names, Value value) {
    for (const auto& [name, v] : names) {
        if (v == value) {
            return name;
        }
    }
    return names.front().first;
}

QJsonObject liveToJson(const LiveSession& live) {
    const LiveFields& f = live.fields;
    return {{QStringLiteral("mode"), nameOf(liveModeNames(), f.mode)},
            {QStringLiteral("port"), f.serial.portName},
            {QStringLiteral("baud_bd"), f.serial.baudRateBd},
            {QStringLiteral("data_bits"), nameOf(dataBitsNames(), f.serial.dataBits)},
            {QStringLiteral("parity"), nameOf(parityNames(), f.serial.parity)},
            {QStringLiteral("stop_bits"), nameOf(stopBitsNames(), f.serial.stopBits)},
            {QStringLiteral("flow_control"), nameOf(flowControlNames(), f.serial.flowControl)},
            {QStringLiteral("frame_format"), f.frameFormatSpec},
            {QStringLiteral("nominal_fs_hz"), f.serial.nominalFsHz},
            {QStringLiteral("auto_reconnect"), f.serial.autoReconnect},
            {QStringLiteral("record"), f.record},
            {QStringLiteral("record_folder"), f.serial.recordFolder},
            {QStringLiteral("replay_file"), f.replayFile},
            {QStringLiteral("replay_speed"), f.replaySpeed},
            {QStringLiteral("window_s"), live.windowS}};
}

LiveSession liveFromJson(const JsonFields& json) {
    LiveSession live;
    LiveFields& f = live.fields;
    f.mode = json.choice(QStringLiteral("mode"), liveModeNames());
    f.serial.portName = json.text(QStringLiteral("port"));
    const double baud = json.numberIn(QStringLiteral("baud_bd"), 0.0, 1e9);
    if (baud != std::floor(baud)) {
        json.fail(QStringLiteral("baud_bd"), QStringLiteral("a whole number of Bd"));
    }
    f.serial.baudRateBd = static_cast<qint32>(baud);
    f.serial.dataBits = json.choice(QStringLiteral("data_bits"), dataBitsNames());
    f.serial.parity = json.choice(QStringLiteral("parity"), parityNames());
    f.serial.stopBits = json.choice(QStringLiteral("stop_bits"), stopBitsNames());
    f.serial.flowControl = json.choice(QStringLiteral("flow_control"), flowControlNames());
    f.frameFormatSpec = json.text(QStringLiteral("frame_format"));
    f.serial.nominalFsHz = json.numberIn(QStringLiteral("nominal_fs_hz"), 0.0, kLiveMaxNominalFsHz);
    f.serial.autoReconnect = json.boolean(QStringLiteral("auto_reconnect"));
    f.record = json.boolean(QStringLiteral("record"));
    f.serial.recordFolder = json.text(QStringLiteral("record_folder"));
    f.replayFile = json.text(QStringLiteral("replay_file"));
    f.replaySpeed = json.numberIn(QStringLiteral("replay_speed"), 0.0, kLiveMaxReplaySpeed);
    live.windowS = json.numberIn(QStringLiteral("window_s"), LiveComputation::kMinWindowS,
                                 LiveComputation::kMaxWindowS);
    return live;
}

QJsonObject adaptiveToJson(const AdaptiveSession& adaptive) {
    const AdaptiveOptions& o = adaptive.options;
    return {{QStringLiteral("enabled"), adaptive.enabled},
            {QStringLiteral("min_q_omega_deg_per_h"), o.minQOmegaDegH},
            {QStringLiteral("max_q_omega_deg_per_h"), o.maxQOmegaDegH},
            {QStringLiteral("models_per_decade"), o.modelsPerDecade},
            {QStringLiteral("switch_rate_per_s"), o.switchRatePerS}};
}

AdaptiveSession adaptiveFromJson(const JsonFields& fields) {
    AdaptiveSession adaptive;
    adaptive.enabled = fields.boolean(QStringLiteral("enabled"));
    AdaptiveOptions& o = adaptive.options;
    // The ranges of the filter panel's editors.
    o.minQOmegaDegH =
        fields.numberIn(QStringLiteral("min_q_omega_deg_per_h"), adaptive_limits::kMinBankQOmega,
                        adaptive_limits::kMaxBankQOmega);
    o.maxQOmegaDegH =
        fields.numberIn(QStringLiteral("max_q_omega_deg_per_h"), adaptive_limits::kMinBankQOmega,
                        adaptive_limits::kMaxBankQOmega);
    const double perDecade = fields.numberIn(QStringLiteral("models_per_decade"), 1.0,
                                             adaptive_limits::kMaxModelsPerDecade);
    if (perDecade != std::floor(perDecade)) {
        fields.fail(QStringLiteral("models_per_decade"), QStringLiteral("a whole number"));
    }
    o.modelsPerDecade = static_cast<int>(perDecade);
    o.switchRatePerS = fields.number(QStringLiteral("switch_rate_per_s"));
    try {
        validate(o);
    } catch (const std::invalid_argument& error) {
        fields.fail(QStringLiteral("max_q_omega_deg_per_h"), QString::fromUtf8(error.what()));
    }
    return adaptive;
}

} // namespace

QByteArray sessionToJson(const Session& session, const QString& sessionDirectory) {
    const ReferenceValues& r = session.referenceValues;
    QJsonObject reference{{QStringLiteral("mode"), referenceModeName(session.referenceMode)},
                          {QStringLiteral("constant_dps"), r.constantDps},
                          {QStringLiteral("amplitude_dps"), r.amplitudeDps},
                          {QStringLiteral("frequency_hz"), r.frequencyHz},
                          {QStringLiteral("phase_deg"), r.phaseDeg},
                          {QStringLiteral("offset_dps"), r.offsetDps},
                          {QStringLiteral("fit_min_hz"), r.fitMinHz},
                          {QStringLiteral("fit_max_hz"), r.fitMaxHz}};
    QJsonObject view{{QStringLiteral("compared_gyro"), session.comparedGyro + 1}};
    if (session.view) {
        view[QStringLiteral("t0_s")] = session.view->t0S;
        view[QStringLiteral("t1_s")] = session.view->t1S;
    }
    QJsonObject root{{QStringLiteral("format"), QStringLiteral("vgyro-session")},
                     {QStringLiteral("version"), kSessionFormatVersion},
                     {QStringLiteral("array"), arrayToJson(session.array)},
                     {QStringLiteral("q_omega_deg_per_h"), session.qOmega},
                     {QStringLiteral("reference"), reference},
                     {QStringLiteral("view"), view}};
    if (session.origin) { // a live-only session has none
        root[QStringLiteral("source")] = originToJson(*session.origin, sessionDirectory);
    }
    if (session.live) {
        root[QStringLiteral("live")] = liveToJson(*session.live);
    }
    if (session.adaptive) {
        root[QStringLiteral("adaptive")] = adaptiveToJson(*session.adaptive);
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Session sessionFromJson(const QByteArray& json, const QString& fileName,
                        const QString& sessionDirectory) {
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        // Line and column of the byte offset, as an editor shows them.
        const QByteArray before = json.left(error.offset);
        const qsizetype line = before.count('\n') + 1;
        const qsizetype column = error.offset - (before.lastIndexOf('\n') + 1) + 1;
        throw JsonFieldError(QStringLiteral("%1:%2:%3: not valid JSON: %4")
                                 .arg(fileName)
                                 .arg(line)
                                 .arg(column)
                                 .arg(error.errorString())
                                 .toStdString());
    }
    if (!document.isObject()) {
        throw JsonFieldError((fileName + QStringLiteral(": expected a JSON object")).toStdString());
    }
    const JsonFields root(document.object(), fileName, QString());
    if (!root.has(QStringLiteral("format")) ||
        root.text(QStringLiteral("format")) != QLatin1String("vgyro-session")) {
        root.fail(QStringLiteral("format"), QStringLiteral("\"vgyro-session\""));
    }
    if (root.number(QStringLiteral("version")) != kSessionFormatVersion) {
        root.fail(QStringLiteral("version"), QString::number(kSessionFormatVersion));
    }
    Session session;
    if (root.has(QStringLiteral("source"))) {
        session.origin = originFromJson(root.object(QStringLiteral("source")), sessionDirectory);
    }
    session.array = arrayFromJson(root.object(QStringLiteral("array")));
    session.qOmega = root.number(QStringLiteral("q_omega_deg_per_h"));
    if (!(session.qOmega > 0.0)) {
        root.fail(QStringLiteral("q_omega_deg_per_h"), QStringLiteral("a number > 0"));
    }
    const JsonFields reference = root.object(QStringLiteral("reference"));
    try {
        session.referenceMode = referenceModeFromName(reference.text(QStringLiteral("mode")));
    } catch (const std::invalid_argument& e) {
        reference.fail(QStringLiteral("mode"), QString::fromStdString(e.what()));
    }
    session.referenceValues = {reference.number(QStringLiteral("constant_dps")),
                               reference.number(QStringLiteral("amplitude_dps")),
                               reference.number(QStringLiteral("frequency_hz")),
                               reference.number(QStringLiteral("phase_deg")),
                               reference.number(QStringLiteral("offset_dps")),
                               reference.number(QStringLiteral("fit_min_hz")),
                               reference.number(QStringLiteral("fit_max_hz"))};
    const JsonFields view = root.object(QStringLiteral("view"));
    // A gyro's number, 1 .. kMaxGyroChannels, or 0 for none (saved without data).
    session.comparedGyro =
        view.wholeNumberIn(QStringLiteral("compared_gyro"), 0, kMaxGyroChannels) - 1;
    if (view.has(QStringLiteral("t0_s"))) {
        session.view =
            TimeRange{view.number(QStringLiteral("t0_s")), view.number(QStringLiteral("t1_s"))};
        if (!(session.view->t0S < session.view->t1S)) {
            view.fail(QStringLiteral("t1_s"), QStringLiteral("a time after t0_s"));
        }
    }
    if (root.has(QStringLiteral("live"))) {
        session.live = liveFromJson(root.object(QStringLiteral("live")));
    }
    if (root.has(QStringLiteral("adaptive"))) {
        session.adaptive = adaptiveFromJson(root.object(QStringLiteral("adaptive")));
    }
    return session;
}

void writeSessionFile(const QString& path, const Session& session) {
    QSaveFile file(path);
    const QByteArray json = sessionToJson(session, QFileInfo(path).absolutePath());
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
        throw JsonFieldError(QStringLiteral("%1: cannot write the session: %2")
                                 .arg(path, file.errorString())
                                 .toStdString());
    }
}

Session readSessionFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw JsonFieldError(QStringLiteral("%1: cannot read the session: %2")
                                 .arg(path, file.errorString())
                                 .toStdString());
    }
    return sessionFromJson(file.readAll(), path, QFileInfo(path).absolutePath());
}

} // namespace vgyro::ui
