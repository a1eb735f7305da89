#pragma once
// Loading and storing unsigned integers of a chosen byte order, independent of the host's.

#include "core/stream/frame_format.hpp"

#include <cstddef>
#include <cstdint>

namespace vgyro::bytes {

template <typename Unsigned> Unsigned load(const std::uint8_t* data, ByteOrder order) {
    Unsigned value = 0;
    for (std::size_t i = 0; i < sizeof(Unsigned); ++i) {
        const std::size_t source = order == ByteOrder::Little ? sizeof(Unsigned) - 1 - i : i;
        value = static_cast<Unsigned>((value << 8) | data[source]);
    }
    return value;
}

template <typename Unsigned> void store(Unsigned value, std::uint8_t* data, ByteOrder order) {
    for (std::size_t i = 0; i < sizeof(Unsigned); ++i) {
        const std::size_t target = order == ByteOrder::Little ? i : sizeof(Unsigned) - 1 - i;
        data[target] = static_cast<std::uint8_t>(value >> (8 * i));
    }
}

} // namespace vgyro::bytes
