#pragma once
// The filters' threads run a little behind the GUI thread: with as many busy threads as
// cores (both models at once on a two-core machine), the GUI thread would otherwise wait
// for a time slice while the plots have something to draw.

namespace vgyro {

// Lowers the calling thread's scheduling weight (nice +5 on Linux; nothing elsewhere).
void runBehindTheGuiThread();

} // namespace vgyro
