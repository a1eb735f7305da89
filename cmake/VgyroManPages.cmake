# Man pages of vgyro-cli and vgyro, made by help2man from the programs' own --help and
# --version (cmake/help2man.cmake). The target vgyro_man_pages is not part of ALL: it runs the
# programs, which a sanitizer build should not do while building; scripts/package builds it.
# The pages are installed when they have been built (share/man/man1).
find_program(HELP2MAN_EXECUTABLE help2man DOC "help2man, to make the man pages")
if(NOT HELP2MAN_EXECUTABLE)
  message(STATUS "help2man not found: no man pages (scripts/install-deps installs it)")
  return()
endif()

set(vgyro_man_dir "${PROJECT_BINARY_DIR}/man")
set(vgyro_man_pages "")

# vgyro_man_page(<target> "<one-line description>" [SUBCOMMANDS])
function(vgyro_man_page target description)
  set(page "${vgyro_man_dir}/${target}.1.gz")
  set(subcommands OFF)
  if("SUBCOMMANDS" IN_LIST ARGN)
    set(subcommands ON)
  endif()
  add_custom_command(
    OUTPUT "${page}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${vgyro_man_dir}"
    COMMAND "${CMAKE_COMMAND}" "-DHELP2MAN=${HELP2MAN_EXECUTABLE}" "-DPROGRAM=$<TARGET_FILE:${target}>"
            "-DNAME=${description}" "-DOUTPUT=${page}" "-DSUBCOMMANDS=${subcommands}"
            -P "${PROJECT_SOURCE_DIR}/cmake/help2man.cmake"
    DEPENDS ${target} "${PROJECT_SOURCE_DIR}/cmake/help2man.cmake"
    COMMENT "Man page of ${target} (help2man)"
    VERBATIM)
  install(FILES "${page}" DESTINATION share/man/man1 OPTIONAL)
  set(vgyro_man_pages ${vgyro_man_pages} "${page}" PARENT_SCOPE)
endfunction()

vgyro_man_page(vgyro-cli "fuse a MEMS gyro array with Kalman filters (command line)" SUBCOMMANDS)
if(TARGET vgyro)
  vgyro_man_page(vgyro "fuse a MEMS gyro array with Kalman filters (desktop application)")
endif()
add_custom_target(vgyro_man_pages DEPENDS ${vgyro_man_pages})
