// The frame-format spec parser on arbitrary text: the first line is the spec, the rest
// bytes for a parser of the format. Only FrameFormatError may leave parse(), and a spec it
// accepts must read back to the same format (the spec is stored in sessions).

#include "core/stream/frame_parser.hpp"
#include "fuzz/fuzz_input.hpp"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vgyro;
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const std::size_t lineEnd = std::min(input.find('\n'), input.size());
    FrameFormat format;
    try {
        format = FrameFormat::parse(input.substr(0, lineEnd));
    } catch (const FrameFormatError&) {
        return 0;
    }
    if (!(FrameFormat::parse(format.spec()) == format)) {
        fuzz::invariantFailed("parse(f.spec()) == f");
    }
    FrameParser parser(format);
    SampleBlock block;
    parser.feed(input.substr(std::min(lineEnd + 1, input.size())), block);
    parser.finish(block);
    return 0;
}
