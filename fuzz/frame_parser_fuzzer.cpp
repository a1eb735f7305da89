// The live frame parser on arbitrary bytes in arbitrary chunks. The first byte picks one of
// a few formats (ASCII and binary, each checksum and sample type), the second the chunk
// size. It must never throw, and its counters must account for every frame it saw.

#include "core/stream/frame_parser.hpp"
#include "fuzz/fuzz_input.hpp"

#include <array>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vgyro;
    static constexpr std::array<std::string_view, 8> kFormats = {
        "ascii:gyros=3",
        "ascii:gyros=2,sep=semicolon,counter=8,time,reference,scale=0.01",
        "ascii:gyros=4,sep=space,counter",
        "binary:gyros=2,type=int16,order=le,sync=AA55,counter=16,checksum=crc16",
        "binary:gyros=3,type=int32,order=be,sync=A5,counter=8,reference,checksum=sum8",
        "binary:gyros=1,type=float32,order=le,sync=DEADBEEF,checksum=xor",
        "binary:gyros=2,type=float32,order=be,sync=AA55,reference",
        "ascii:gyros=1,sep=tab,counter=16,time",
    };
    if (size < 2) {
        return 0;
    }
    FrameParser parser(FrameFormat::parse(kFormats[data[0] % kFormats.size()]));
    const std::size_t chunk = 1 + data[1] % 64;
    SampleBlock block;
    for (std::size_t at = 2; at < size; at += chunk) {
        parser.feed(std::span(data + at, std::min(chunk, size - at)), block);
    }
    parser.finish(block);
    const FrameParserStats& stats = parser.stats();
    if (static_cast<std::uint64_t>(block.sampleCount()) != stats.framesOk) {
        fuzz::invariantFailed("every ok frame is one sample");
    }
    if (stats.bytesIn != size - 2) {
        fuzz::invariantFailed("every byte is counted");
    }
    return 0;
}
