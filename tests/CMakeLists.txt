find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs are compiled at -O1 in the optimised builds: what they test is the
# libraries' code, built at -O2; their own bodies gain nothing from -O2 and took a third of the
# release build's compile time with it (filters_test.cpp: 32.3 s of user CPU at -O2, 24.3 s at
# -O1). Without fast-math both give the same floating-point results.
add_compile_options($<$<CONFIG:RelWithDebInfo,Release>:-O1>)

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
