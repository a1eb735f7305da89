#include "core/stream/checksum.hpp"

#include <array>

namespace vgyro {

namespace {

// One table lookup per byte instead of eight shift steps.
constexpr std::array<std::uint16_t, 256> makeCrc16Table() {
    std::array<std::uint16_t, 256> table{};
    for (unsigned byte = 0; byte < 256; ++byte) {
        unsigned crc = byte << 8U;
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000U) != 0 ? (crc << 1U) ^ 0x1021U : crc << 1U;
        }
        table[byte] = static_cast<std::uint16_t>(crc & 0xFFFFU);
    }
    return table;
}

constexpr std::array<std::uint16_t, 256> kCrc16Table = makeCrc16Table();

} // namespace

std::uint8_t sum8(std::span<const std::uint8_t> bytes) {
    unsigned sum = 0;
    for (const std::uint8_t byte : bytes) {
        sum += byte;
    }
    return static_cast<std::uint8_t>(sum);
}

std::uint8_t xor8(std::span<const std::uint8_t> bytes) {
    std::uint8_t value = 0;
    for (const std::uint8_t byte : bytes) {
        value ^= byte;
    }
    return value;
}

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes) {
    std::uint16_t crc = 0xFFFF;
    for (const std::uint8_t byte : bytes) {
        crc = static_cast<std::uint16_t>((crc << 8) ^ kCrc16Table[((crc >> 8) ^ byte) & 0xFFU]);
    }
    return crc;
}

std::uint32_t computeChecksum(Checksum kind, std::span<const std::uint8_t> bytes) {
    switch (kind) {
    case Checksum::None:
        return 0;
    case Checksum::Sum8:
        return sum8(bytes);
    case Checksum::Xor8:
        return xor8(bytes);
    case Checksum::Crc16:
        return crc16CcittFalse(bytes);
    }
    return 0;
}

} // namespace vgyro
