find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per source file: tests/core/<area>_test.cpp -> vgyro_<area>_test.
function(vgyro_add_test source)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(vgyro_${name} "${source}")
  target_link_libraries(vgyro_${name} PRIVATE ${ARGN} GTest::gtest_main vgyro_build_options)
  vgyro_reuse_core_pch(vgyro_${name})
  gtest_discover_tests(vgyro_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
if(VGYRO_BUILD_UI)
  add_subdirectory(ui)
endif()
