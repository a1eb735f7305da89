// The one source of vgyro_qt_test_pch: CMake builds a target's precompiled header only for a
// target with a source; the Qt tests reuse it.
