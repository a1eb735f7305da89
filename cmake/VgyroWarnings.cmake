# Project-wide warning set and floating-point rules, applied per target.
add_library(vgyro_build_options INTERFACE)
target_compile_options(vgyro_build_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  # No fused multiply-add contraction: the simulator must give the same bits on every
  # platform, whatever the compiler is allowed to fuse there.
  -ffp-contract=off)
if(VGYRO_WARNINGS_AS_ERRORS)
  target_compile_options(vgyro_build_options INTERFACE -Werror)
endif()
