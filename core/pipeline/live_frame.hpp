#pragma once
// A live frame at the resolution of the screen. The window's time span is cut into one
// column per pixel of the plots; in each column every series keeps its lowest and its highest
// sample, in the order they came, at two time stamps inside the column shared by all series.
// The plots then draw two points per pixel column and still show every sample's extreme, and
// the GUI thread maps and strokes ~2 x columns points per curve instead of every sample.
// Made in the live fusion thread, never on the GUI thread.

#include "core/pipeline/fusion_result.hpp"

namespace vgyro {

// Every sample of the last seconds (what exports and the statistics use) and the same
// decimated for the plots (the same object when there are at most 2 samples per column).
struct LiveFrame {
    FusionResultPtr samples;
    FusionResultPtr display;
};

// The series of `full` (the recording's rates and reference, the estimates, the reference
// and the errors) decimated to `columns` pixel columns over the span of its time stamps.
// Columns without samples (a gap in the stream) are left out. Non-finite values are skipped;
// a column with no finite value of a series gets NaN for it. Returns `full` itself when it
// has at most 2 x columns samples or columns < 1.
FusionResultPtr decimateToColumns(const FusionResultPtr& full, int columns);

} // namespace vgyro
