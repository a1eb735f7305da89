# vgyro: the desktop application. Only main() lives here; everything else is vgyro::ui.
set(CMAKE_AUTORCC ON)
add_executable(vgyro main.cpp "${PROJECT_SOURCE_DIR}/resources/vgyro.qrc")
target_link_libraries(vgyro PRIVATE vgyro::ui vgyro_build_options)
set_property(SOURCE main.cpp APPEND PROPERTY COMPILE_DEFINITIONS VGYRO_VERSION="${PROJECT_VERSION}")
install(TARGETS vgyro RUNTIME DESTINATION bin)
install(FILES "${PROJECT_SOURCE_DIR}/resources/vgyro.desktop" DESTINATION share/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/vgyro.svg"
        DESTINATION share/icons/hicolor/scalable/apps)

# A Qwt outside the system's library folders (Debian 12 has no Qwt for Qt 6: scripts/install-deps
# builds it into /usr/local/qwt-<v>) is installed privately next to the program, in
# lib/vgyro, and found there through a RUNPATH relative to the program: the installed tree
# (and the Debian package made of it) needs no Qwt on the target machine.
get_filename_component(_vgyro_qwt_dir "${Qwt_LIBRARY}" DIRECTORY)
if(_vgyro_qwt_dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES OR _vgyro_qwt_dir MATCHES "^/(usr/)?lib")
  set(_vgyro_qwt_private OFF)
else()
  set(_vgyro_qwt_private ON)
endif()
option(VGYRO_INSTALL_PRIVATE_QWT "Install Qwt into lib/vgyro, found by the program's RUNPATH"
       ${_vgyro_qwt_private})
if(VGYRO_INSTALL_PRIVATE_QWT)
  get_filename_component(_vgyro_qwt_file "${Qwt_LIBRARY}" REALPATH)
  # Installed under its SONAME, the name the loader looks for.
  execute_process(COMMAND "${CMAKE_READELF}" -d "${_vgyro_qwt_file}"
                  OUTPUT_VARIABLE _vgyro_qwt_dynamic RESULT_VARIABLE _vgyro_readelf_rc)
  if(NOT _vgyro_readelf_rc EQUAL 0 OR NOT _vgyro_qwt_dynamic MATCHES "Library soname: \\[([^]]+)\\]")
    message(FATAL_ERROR "cannot read the SONAME of ${_vgyro_qwt_file} with '${CMAKE_READELF} -d'")
  endif()
  install(FILES "${_vgyro_qwt_file}" DESTINATION lib/vgyro RENAME "${CMAKE_MATCH_1}")
  # Only the private folder: the link path would add /usr/local/qwt-<v>/lib and matio's
  # HDF5 -dev folder (the loader finds the system's libraries by SONAME without it). The CLI
  # links no Qwt and needs no RUNPATH at all.
  set_target_properties(vgyro PROPERTIES INSTALL_RPATH "$ORIGIN/../lib/vgyro"
                                         INSTALL_RPATH_USE_LINK_PATH OFF)
  set_target_properties(vgyro-cli PROPERTIES INSTALL_RPATH_USE_LINK_PATH OFF)
endif()
