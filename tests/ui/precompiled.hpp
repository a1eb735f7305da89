// The headers every Qt test includes, parsed once for all of them (REUSE_FROM in
// CMakeLists.txt): QtTest and the widgets cost about 4 s per test source otherwise.
#pragma once

#include "ui/precompiled.hpp"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
