# Qt tests (QtTest): one program per source, run headless on the offscreen platform.
# Imported targets are directory-scoped: find Qt's test module here as well.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)

# The Qt tests' bodies drive widgets and wait for signals: what they test runs in the ui
# library (optimised); unoptimised, they compile in about a third less CPU under the
# sanitizers (plots_test.cpp: 11.3 s at -O1, 8.1 s at -O0, asan, without the header).
add_compile_options(-O0)

# The Qt tests' precompiled header, built once in this object library and reused by every
# test (same compiler flags: the same libraries, Qt6::Test and the build options).
add_library(vgyro_qt_test_pch OBJECT precompiled_header_owner.cpp)
target_link_libraries(vgyro_qt_test_pch PRIVATE vgyro::ui Qt6::Test vgyro_build_options)
target_precompile_headers(vgyro_qt_test_pch PRIVATE precompiled.hpp)

# vgyro_add_qt_test(<source> [NO_PCH] [libraries...]): tests/ui/<name>.cpp -> vgyro_<name>,
# one ctest entry of the same name, run with QT_QPA_PLATFORM=offscreen. NO_PCH: without the
# shared precompiled header, whose object library needs the whole ui library built.
function(vgyro_add_qt_test source)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_PCH" "" "")
  get_filename_component(name "${source}" NAME_WE)
  add_executable(vgyro_${name} "${source}")
  set_target_properties(vgyro_${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(vgyro_${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} Qt6::Test
                                              vgyro_build_options)
  if(NOT arg_NO_PCH)
    target_precompile_headers(vgyro_${name} REUSE_FROM vgyro_qt_test_pch)
  endif()
  add_test(NAME ui.${name} COMMAND vgyro_${name})
  set_tests_properties(ui.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    TIMEOUT 300
    LABELS ui)
endfunction()

vgyro_add_qt_test(plot_export_test.cpp vgyro::ui)
vgyro_add_qt_test(fusion_worker_test.cpp vgyro::ui vgyro::sim)
vgyro_add_qt_test(plots_test.cpp vgyro::ui)
vgyro_add_qt_test(main_window_test.cpp vgyro::ui)
target_compile_definitions(vgyro_main_window_test
  PRIVATE VGYRO_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/sample-data"
          VGYRO_CLI_PATH="$<TARGET_FILE:vgyro-cli>")
add_dependencies(vgyro_main_window_test vgyro-cli)
# Every plot drawn from real core data; the PNGs stay in the build tree for review.
vgyro_add_qt_test(plots_gallery_test.cpp vgyro::ui)
target_compile_definitions(vgyro_plots_gallery_test PRIVATE
  VGYRO_PLOTS_GALLERY_DIR="${CMAKE_CURRENT_BINARY_DIR}/plots-gallery")
vgyro_add_qt_test(serial_live_source_test.cpp vgyro::ui util)
vgyro_add_qt_test(replay_live_source_test.cpp vgyro::ui)
vgyro_add_qt_test(live_source_panel_test.cpp vgyro::ui)
# On the stream plumbing alone: the tsan preset builds it without the widgets.
vgyro_add_qt_test(live_pipeline_test.cpp NO_PCH vgyro::ui_stream)
vgyro_add_qt_test(live_window_test.cpp vgyro::ui util)
vgyro_add_qt_test(live_faults_test.cpp vgyro::ui util)
# The dialog's pictures stay in the build tree for review.
vgyro_add_qt_test(column_mapping_test.cpp vgyro::ui)
target_compile_definitions(vgyro_column_mapping_test PRIVATE
  VGYRO_COLUMN_MAPPING_PNG_DIR="${CMAKE_CURRENT_BINARY_DIR}")
vgyro_add_qt_test(live_fusion_test.cpp vgyro::ui vgyro::sim)
vgyro_add_qt_test(live_session_test.cpp vgyro::ui)
target_compile_definitions(vgyro_live_session_test PRIVATE
  VGYRO_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/fuzz/corpus")
# The GUI program in its own process, started as a user starts it.
vgyro_add_qt_test(gui_start_test.cpp vgyro::ui)
target_compile_definitions(vgyro_gui_start_test PRIVATE
  VGYRO_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/sample-data"
  VGYRO_GUI_PATH="$<TARGET_FILE:vgyro>")
add_dependencies(vgyro_gui_start_test vgyro)
vgyro_add_qt_test(log_spin_box_test.cpp vgyro::ui)
vgyro_add_qt_test(zoom_test.cpp vgyro::ui)
vgyro_add_qt_test(bode_plot_test.cpp vgyro::ui)
vgyro_add_qt_test(small_screen_test.cpp vgyro::ui)
vgyro_add_qt_test(export_actions_test.cpp vgyro::ui)
vgyro_add_qt_test(sweep_dialog_test.cpp vgyro::ui)
target_compile_definitions(vgyro_sweep_dialog_test PRIVATE
  VGYRO_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/sample-data")
vgyro_add_qt_test(tuning_view_test.cpp vgyro::ui vgyro::sim)
target_compile_definitions(vgyro_tuning_view_test
  PRIVATE VGYRO_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/sample-data")
# On a real X server with a window manager only (scripts/test-xcb runs it with xdotool): built
# with the other tests, but no ctest entry, since ctest runs on the offscreen platform.
add_executable(vgyro_desktop_xcb_test desktop_xcb_test.cpp)
set_target_properties(vgyro_desktop_xcb_test PROPERTIES AUTOMOC ON)
target_link_libraries(vgyro_desktop_xcb_test PRIVATE vgyro::ui Qt6::Test vgyro_build_options)
target_precompile_headers(vgyro_desktop_xcb_test REUSE_FROM vgyro_qt_test_pch)
target_compile_definitions(vgyro_desktop_xcb_test PRIVATE
  VGYRO_SAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/sample-data")
