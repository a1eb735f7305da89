#pragma once
// The frame checksums of FrameFormat: 8-bit sum, 8-bit XOR and CRC-16/CCITT-FALSE.

#include "core/stream/frame_format.hpp"

#include <cstdint>
#include <span>

namespace vgyro {

std::uint8_t sum8(std::span<const std::uint8_t> bytes);
std::uint8_t xor8(std::span<const std::uint8_t> bytes);
// Polynomial 0x1021, initial value 0xFFFF, not reflected, no final XOR ("123456789" gives
// 0x29B1).
std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes);
// The checksum of the given kind; 0 for Checksum::None.
std::uint32_t computeChecksum(Checksum kind, std::span<const std::uint8_t> bytes);

} // namespace vgyro
