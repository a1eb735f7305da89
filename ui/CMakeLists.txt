# The Qt user interface (widgets, Qwt plots, worker thread, serial adapter, exporters).
# vgyro::ui is a static library of everything Qt; app/ holds only the main functions.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Svg PrintSupport SerialPort Test)
find_package(Qwt 6.2 REQUIRED)
message(STATUS "Qwt ${Qwt_VERSION}: ${Qwt_LIBRARY}")

set(CMAKE_AUTOMOC ON)

# Every source below ui/ belongs to the library; headers are listed so AUTOMOC sees Q_OBJECT
# classes declared in them. Included from the repository root: #include "ui/export/plot_export.hpp".
file(GLOB_RECURSE vgyro_ui_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp")

# The live stream's plumbing on Qt Core alone: the queue behind every live source, the
# decoder of frames into blocks and the recorder. A library of its own, so the thread
# sanitizer build, which checks their hand-offs, needs no widgets.
set(vgyro_ui_stream_sources live/live_source.cpp live/live_source.hpp live/stream_decoder.cpp
    live/stream_decoder.hpp live/live_recorder.cpp live/live_recorder.hpp)
list(TRANSFORM vgyro_ui_stream_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
list(REMOVE_ITEM vgyro_ui_sources ${vgyro_ui_stream_sources})
add_library(vgyro_ui_stream STATIC ${vgyro_ui_stream_sources})
add_library(vgyro::ui_stream ALIAS vgyro_ui_stream)
target_include_directories(vgyro_ui_stream PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vgyro_ui_stream PUBLIC vgyro::core Qt6::Core PRIVATE vgyro_build_options)
vgyro_unity_build(vgyro_ui_stream)

add_library(vgyro_ui STATIC ${vgyro_ui_sources})
add_library(vgyro::ui ALIAS vgyro_ui)
target_include_directories(vgyro_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vgyro_ui
  PUBLIC vgyro::ui_stream vgyro::core Qwt::Qwt Qt6::Widgets Qt6::Svg Qt6::PrintSupport
         Qt6::SerialPort
  PRIVATE vgyro_build_options)
target_precompile_headers(vgyro_ui PRIVATE precompiled.hpp)
vgyro_unity_build(vgyro_ui)
