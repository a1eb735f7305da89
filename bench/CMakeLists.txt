find_package(benchmark REQUIRED)
# Google Benchmark programs; `cmake --build <dir> --target bench` builds and runs them all.
add_custom_target(bench)
function(vgyro_add_benchmark source)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(vgyro_${name} "${source}")
  target_link_libraries(vgyro_${name} PRIVATE ${ARGN} benchmark::benchmark_main vgyro_build_options)
  add_custom_command(TARGET bench POST_BUILD COMMAND vgyro_${name} --benchmark_min_time=0.5
                     WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" VERBATIM)
  add_dependencies(bench vgyro_${name})
endfunction()
vgyro_add_benchmark(csv_bench.cpp vgyro::io)
vgyro_add_benchmark(filters_bench.cpp vgyro::analysis vgyro::filters vgyro::sim)
vgyro_add_benchmark(allan_bench.cpp vgyro::analysis vgyro::sim)
