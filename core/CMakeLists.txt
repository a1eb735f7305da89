# The core: pure C++ and Eigen, no Qt. One static library per concept folder, so each can
# be tested, fuzzed and benchmarked alone; vgyro::core bundles them.

function(vgyro_core_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  add_library(vgyro_${name} STATIC ${sources})
  add_library(vgyro::${name} ALIAS vgyro_${name})
  target_include_directories(vgyro_${name} PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(vgyro_${name} PUBLIC Eigen3::Eigen ${ARGN} PRIVATE vgyro_build_options)
  if(NOT name STREQUAL "model")
    vgyro_reuse_core_pch(vgyro_${name})
  endif()
  vgyro_unity_build(vgyro_${name})
endfunction()

# The core's precompiled header (Eigen and the standard headers of core/precompiled.hpp),
# built once by vgyro_model, with clang (the sanitizer build) only: GCC 12 reports false
# -Warray-bounds errors in std::string concatenations through its precompiled header that
# the same sources without it, or with the header included as text, do not have.
# vgyro_reuse_core_pch(target): the target's sources get it. Only for targets compiled with
# the core's flags (not the Qt ones, whose -fPIC differs).
function(vgyro_reuse_core_pch target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_precompile_headers(${target} REUSE_FROM vgyro_model)
  endif()
endfunction()

vgyro_core_library(model model)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_precompile_headers(vgyro_model PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/precompiled.hpp")
endif()
vgyro_core_library(sim sim vgyro::model)
vgyro_core_library(io io vgyro::model)
# GLOBAL: the MAT file tests write their fixtures with matio directly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
# zlib: the MAT structure check inflates compressed variables before matio reads them.
find_package(ZLIB REQUIRED)
target_link_libraries(vgyro_io PRIVATE PkgConfig::MATIO ZLIB::ZLIB)
# The engine's per-sample loops, one instantiation per array size and vector width: the
# longest translation unit of every build, so alone, beside the unity batches.
set_source_files_properties(filters/kalman_engine.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
vgyro_core_library(filters filters vgyro::model)
find_package(Threads REQUIRED)
vgyro_core_library(analysis analysis vgyro::model vgyro::filters vgyro::io Threads::Threads)
# stream reads captures into recordings with the io library's timing analysis.
vgyro_core_library(stream stream vgyro::model vgyro::io)
vgyro_core_library(pipeline pipeline vgyro::model vgyro::filters vgyro::analysis vgyro::io)

add_library(vgyro_core INTERFACE)
add_library(vgyro::core ALIAS vgyro_core)
target_link_libraries(vgyro_core INTERFACE vgyro::model vgyro::sim vgyro::io vgyro::filters
                                           vgyro::analysis vgyro::stream vgyro::pipeline)
