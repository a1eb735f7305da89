#pragma once
// main() of the benchmarks that need a Qt application around them: one that outlives every
// benchmark and the worker threads they start.

#include <QApplication>
#include <QCoreApplication>
#include <QStandardPaths>
#include <benchmark/benchmark.h>

namespace vgyro::bench {

// Runs the registered benchmarks inside `Application`, built from argc/argv.
template <typename Application> int runBenchmarksIn(int argc, char** argv) {
    Application app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

// For benchmarks of the real window: offscreen unless a platform is chosen, and settings
// in a test location so that a run neither reads nor changes the user's.
inline int runWindowBenchmarks(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QStandardPaths::setTestModeEnabled(true);
    return runBenchmarksIn<QApplication>(argc, argv);
}

} // namespace vgyro::bench
