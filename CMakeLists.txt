cmake_minimum_required(VERSION 3.25)
project(vgyro VERSION 0.1.0 DESCRIPTION "Virtual gyroscope: Kalman fusion of MEMS gyro arrays" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# Installed programs keep the RUNPATH to libraries outside the system directories; the build
# tree gets it anyway. A private Qwt build (/usr/local/qwt-<v>) is installed next to the
# program instead, with a RUNPATH relative to it (app/gui/CMakeLists.txt).
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

option(VGYRO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VGYRO_BUILD_UI "Build the Qt user interface" ON)
option(VGYRO_BUILD_TESTS "Build the tests" ON)
option(VGYRO_BUILD_BENCHMARKS "Build the benchmarks (bench target)" ON)
option(VGYRO_BUILD_FUZZERS "Build the libFuzzer targets (clang; the asan preset)" OFF)

include(VgyroWarnings)
include(VgyroUnityBuild)

# LLVM's linker where there is one (scripts/install-deps installs it): GNU ld took 2.5 s of CPU
# to link one Qt test with its line tables, lld 0.4 s, and a build links about sixty programs.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" VGYRO_HAS_LLD)
if(VGYRO_HAS_LLD)
  add_link_options("-fuse-ld=lld")
endif()

# Clang's precompiled headers are used by their .pch alone, without CMake's extra
# "-Xclang -include -Xclang <absolute path of cmake_pch.hxx>": ccache does not make a path
# after -Xclang relative, so every user of a header missed the cache in a clone at another
# path. The .pch's own paths are handled by cmake/compiler-launcher, the presets' launcher.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(CMAKE_CXX_COMPILE_OPTIONS_USE_PCH -Xclang -include-pch -Xclang <PCH_FILE>)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)
if(VGYRO_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(VGYRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VGYRO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VGYRO_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(VgyroPackaging)
