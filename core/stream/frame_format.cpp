#include "core/stream/frame_format.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

namespace vgyro {

namespace {

constexpr std::string_view kAsciiKeys = "gyros, sep, counter, time, reference, scale";
constexpr std::string_view kBinaryKeys =
    "gyros, type, order, sync, counter, reference, checksum, scale";

std::string quoted(std::string_view text) {
    return "'" + std::string(text) + "'";
}

// A spec error that repeats the spec, so the message stands alone in a status line.
[[noreturn]] void fail(std::string_view spec, const std::string& what) {
    throw FrameFormatError("frame format " + quoted(spec) + ": " + what);
}

std::optional<int> parseInt(std::string_view text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || text.empty()) {
        return std::nullopt;
    }
    return value;
}

std::optional<double> parseDouble(std::string_view text) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || text.empty()) {
        return std::nullopt;
    }
    return value;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

template <typename Enum, std::size_t Count>
std::optional<Enum> enumFromName(std::string_view name, const Enum (&values)[Count]) {
    for (const Enum value : values) {
        if (specName(value) == name) {
            return value;
        }
    }
    return std::nullopt;
}

std::string doubleText(double value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return {text, result.ptr};
}

struct SpecItem {
    std::string_view key;
    std::optional<std::string_view> value;
};

std::vector<SpecItem> splitItems(std::string_view spec, std::string_view settings) {
    std::vector<SpecItem> items;
    std::set<std::string_view> seen;
    while (!settings.empty()) {
        const std::size_t comma = settings.find(',');
        const std::string_view item = settings.substr(0, comma);
        settings =
            comma == std::string_view::npos ? std::string_view{} : settings.substr(comma + 1);
        if (item.empty()) {
            fail(spec, "empty setting between commas; expected key or key=value");
        }
        const std::size_t equals = item.find('=');
        SpecItem parsed{item.substr(0, equals), std::nullopt};
        if (equals != std::string_view::npos) {
            parsed.value = item.substr(equals + 1);
        }
        if (!seen.insert(parsed.key).second) {
            fail(spec, "key " + quoted(parsed.key) + " is given twice");
        }
        items.push_back(parsed);
    }
    return items;
}

std::string_view requireValue(std::string_view spec, const SpecItem& item,
                              std::string_view expected) {
    if (!item.value || item.value->empty()) {
        fail(spec, "key " + quoted(item.key) + " needs a value: " + std::string(expected));
    }
    return *item.value;
}

void requireFlag(std::string_view spec, const SpecItem& item) {
    if (item.value) {
        fail(spec, "key " + quoted(item.key) + " takes no value, found " + quoted(*item.value));
    }
}

[[noreturn]] void failValue(std::string_view spec, const SpecItem& item, std::string_view what) {
    fail(spec, "key " + quoted(item.key) + ": " + quoted(item.value.value_or("")) + " " +
                   std::string(what));
}

int parseCounterBits(std::string_view spec, const SpecItem& item, FrameEncoding encoding) {
    if (!item.value) {
        if (encoding == FrameEncoding::Binary) {
            fail(spec, "key 'counter' of binary frames needs a width: counter=8, 16 or 32");
        }
        return 32;
    }
    const std::optional<int> bits = parseInt(*item.value);
    if (!bits || (*bits != 8 && *bits != 16 && *bits != 32)) {
        failValue(spec, item, "is not a counter width; expected 8, 16 or 32 (bits)");
    }
    return *bits;
}

void parseSync(std::string_view spec, const SpecItem& item, FrameFormat& format) {
    const std::string_view hex = requireValue(spec, item, "1 to 4 bytes in hex, e.g. sync=AA55");
    const bool lengthOk = hex.size() % 2 == 0 && hex.size() <= 2 * kMaxSyncBytes;
    for (const char c : hex) {
        if (!lengthOk || hexDigit(c) < 0) {
            failValue(spec, item,
                      "is not 1 to 4 bytes in hex; expected 2, 4, 6 or 8 hex "
                      "digits, e.g. AA55");
        }
    }
    format.syncBytes = {};
    format.syncLength = static_cast<int>(hex.size() / 2);
    for (int i = 0; i < format.syncLength; ++i) {
        const auto index = static_cast<std::size_t>(2 * i);
        format.syncBytes[static_cast<std::size_t>(i)] =
            static_cast<std::uint8_t>(hexDigit(hex[index]) * 16 + hexDigit(hex[index + 1]));
    }
}

// Settings both encodings share; false when the key is not one of them.
bool parseCommonItem(std::string_view spec, const SpecItem& item, FrameFormat& format) {
    if (item.key == "gyros") {
        const std::optional<int> count =
            parseInt(requireValue(spec, item, "the number of gyro fields, e.g. gyros=6"));
        if (!count || *count < 1 || *count > kMaxStreamGyros) {
            failValue(spec, item,
                      "is not a gyro count; expected a whole number from 1 to " +
                          std::to_string(kMaxStreamGyros));
        }
        format.gyroCount = *count;
    } else if (item.key == "scale") {
        const std::optional<double> scale =
            parseDouble(requireValue(spec, item, "deg/s per unit, e.g. scale=0.01"));
        if (!scale || !std::isfinite(*scale) || *scale == 0.0) {
            failValue(spec, item,
                      "is not a scale; expected a finite non-zero number (deg/s "
                      "per unit), e.g. 0.01");
        }
        format.scaleDpsPerUnit = *scale;
    } else if (item.key == "counter") {
        format.hasCounter = true;
        format.counterBits = parseCounterBits(spec, item, format.encoding);
    } else if (item.key == "reference") {
        requireFlag(spec, item);
        format.hasReference = true;
    } else {
        return false;
    }
    return true;
}

bool parseAsciiItem(std::string_view spec, const SpecItem& item, FrameFormat& format) {
    if (item.key == "sep") {
        constexpr FieldSeparator kSeparators[] = {FieldSeparator::Comma, FieldSeparator::Semicolon,
                                                  FieldSeparator::Tab, FieldSeparator::Space};
        const auto separator =
            enumFromName(requireValue(spec, item, "comma, semicolon, tab or space"), kSeparators);
        if (!separator) {
            failValue(spec, item, "is not a separator; expected comma, semicolon, tab or space");
        }
        format.separator = *separator;
    } else if (item.key == "time") {
        requireFlag(spec, item);
        format.hasTime = true;
    } else {
        return false;
    }
    return true;
}

bool parseBinaryItem(std::string_view spec, const SpecItem& item, FrameFormat& format) {
    if (item.key == "type") {
        constexpr SampleType kTypes[] = {SampleType::Int16, SampleType::Int32, SampleType::Float32};
        const auto type = enumFromName(requireValue(spec, item, "int16, int32 or float32"), kTypes);
        if (!type) {
            failValue(spec, item, "is not a sample type; expected int16, int32 or float32");
        }
        format.sampleType = *type;
    } else if (item.key == "order") {
        constexpr ByteOrder kOrders[] = {ByteOrder::Little, ByteOrder::Big};
        const auto order = enumFromName(
            requireValue(spec, item, "le (little endian) or be (big endian)"), kOrders);
        if (!order) {
            failValue(spec, item, "is not a byte order; expected le or be");
        }
        format.byteOrder = *order;
    } else if (item.key == "sync") {
        parseSync(spec, item, format);
    } else if (item.key == "checksum") {
        constexpr Checksum kChecksums[] = {Checksum::None, Checksum::Sum8, Checksum::Xor8,
                                           Checksum::Crc16};
        const auto checksum =
            enumFromName(requireValue(spec, item, "none, sum8, xor or crc16"), kChecksums);
        if (!checksum) {
            failValue(spec, item, "is not a checksum; expected none, sum8, xor or crc16");
        }
        format.checksum = *checksum;
    } else {
        return false;
    }
    return true;
}

} // namespace

std::string_view specName(FieldSeparator separator) {
    switch (separator) {
    case FieldSeparator::Comma:
        return "comma";
    case FieldSeparator::Semicolon:
        return "semicolon";
    case FieldSeparator::Tab:
        return "tab";
    case FieldSeparator::Space:
        return "space";
    }
    return "?";
}

std::string_view specName(SampleType type) {
    switch (type) {
    case SampleType::Int16:
        return "int16";
    case SampleType::Int32:
        return "int32";
    case SampleType::Float32:
        return "float32";
    }
    return "?";
}

std::string_view specName(ByteOrder order) {
    return order == ByteOrder::Little ? "le" : "be";
}

std::string_view specName(Checksum checksum) {
    switch (checksum) {
    case Checksum::None:
        return "none";
    case Checksum::Sum8:
        return "sum8";
    case Checksum::Xor8:
        return "xor";
    case Checksum::Crc16:
        return "crc16";
    }
    return "?";
}

FrameFormat FrameFormat::parse(std::string_view spec) {
    FrameFormat format;
    const std::size_t colon = spec.find(':');
    const std::string_view encodingName = spec.substr(0, colon);
    if (encodingName == "ascii") {
        format.encoding = FrameEncoding::Ascii;
    } else if (encodingName == "binary") {
        format.encoding = FrameEncoding::Binary;
    } else {
        fail(spec, "expected 'ascii:' or 'binary:' followed by settings, e.g. "
                   "ascii:gyros=6,sep=comma");
    }
    const std::string_view settings =
        colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);
    const bool ascii = format.encoding == FrameEncoding::Ascii;
    for (const SpecItem& item : splitItems(spec, settings)) {
        const bool known =
            parseCommonItem(spec, item, format) ||
            (ascii ? parseAsciiItem(spec, item, format) : parseBinaryItem(spec, item, format));
        if (!known) {
            fail(spec, "unknown key " + quoted(item.key) + " for " +
                           std::string(ascii ? "ascii" : "binary") + " frames; expected one of " +
                           std::string(ascii ? kAsciiKeys : kBinaryKeys));
        }
    }
    if (format.gyroCount == 0) {
        fail(spec, "missing key 'gyros' (the number of gyro fields, e.g. gyros=6)");
    }
    format.validate();
    return format;
}

void FrameFormat::validate() const {
    const auto invalid = [](const std::string& what) {
        throw FrameFormatError("frame format: " + what);
    };
    if (gyroCount < 1 || gyroCount > kMaxStreamGyros) {
        invalid("gyro count " + std::to_string(gyroCount) + " is not in 1.." +
                std::to_string(kMaxStreamGyros));
    }
    if (!std::isfinite(scaleDpsPerUnit) || scaleDpsPerUnit == 0.0) {
        invalid("scale " + doubleText(scaleDpsPerUnit) +
                " deg/s per unit is not a finite non-zero number");
    }
    if (hasCounter && counterBits != 8 && counterBits != 16 && counterBits != 32) {
        invalid("counter width " + std::to_string(counterBits) + " is not 8, 16 or 32 bits");
    }
    if (encoding == FrameEncoding::Binary) {
        if (syncLength < 1 || syncLength > kMaxSyncBytes) {
            invalid("sync length " + std::to_string(syncLength) + " is not 1 to 4 bytes");
        }
        if (hasTime) {
            invalid("binary frames carry no time stamp");
        }
    }
}

std::string FrameFormat::spec() const {
    std::string text = encoding == FrameEncoding::Ascii ? "ascii:" : "binary:";
    text += "gyros=" + std::to_string(gyroCount);
    const auto counterText = [this] {
        return encoding == FrameEncoding::Ascii && counterBits == 32
                   ? std::string(",counter")
                   : ",counter=" + std::to_string(counterBits);
    };
    if (encoding == FrameEncoding::Ascii) {
        text += ",sep=" + std::string(specName(separator));
        text += hasCounter ? counterText() : "";
        text += hasTime ? ",time" : "";
        text += hasReference ? ",reference" : "";
    } else {
        text += ",type=" + std::string(specName(sampleType));
        text += ",order=" + std::string(specName(byteOrder));
        text += ",sync=";
        constexpr char kHex[] = "0123456789ABCDEF";
        for (int i = 0; i < syncLength && i < kMaxSyncBytes; ++i) {
            const std::uint8_t byte = syncBytes[static_cast<std::size_t>(i)];
            text += kHex[byte >> 4];
            text += kHex[byte & 0x0F];
        }
        text += hasCounter ? counterText() : "";
        text += hasReference ? ",reference" : "";
        text += ",checksum=" + std::string(specName(checksum));
    }
    text += ",scale=" + doubleText(scaleDpsPerUnit);
    return text;
}

std::size_t FrameFormat::binaryValueBytes() const {
    return sampleType == SampleType::Int16 ? 2 : 4;
}

std::size_t FrameFormat::checksumBytes() const {
    switch (checksum) {
    case Checksum::None:
        return 0;
    case Checksum::Sum8:
    case Checksum::Xor8:
        return 1;
    case Checksum::Crc16:
        return 2;
    }
    return 0;
}

std::size_t FrameFormat::binaryFrameBytes() const {
    const auto values = static_cast<std::size_t>(gyroCount + (hasReference ? 1 : 0));
    const std::size_t counterBytes = hasCounter ? static_cast<std::size_t>(counterBits / 8) : 0;
    return static_cast<std::size_t>(syncLength) + counterBytes + values * binaryValueBytes() +
           checksumBytes();
}

int FrameFormat::asciiFieldCount() const {
    return (hasCounter ? 1 : 0) + (hasTime ? 1 : 0) + gyroCount + (hasReference ? 1 : 0);
}

std::size_t FrameFormat::defaultMaxLineBytes() const {
    return 64 + 32 * static_cast<std::size_t>(asciiFieldCount());
}

char separatorCharacter(FieldSeparator separator) {
    switch (separator) {
    case FieldSeparator::Comma:
        return ',';
    case FieldSeparator::Semicolon:
        return ';';
    case FieldSeparator::Tab:
        return '\t';
    case FieldSeparator::Space:
        return ' ';
    }
    return ',';
}

} // namespace vgyro
