add_subdirectory(cli)
if(VGYRO_BUILD_UI)
  add_subdirectory(gui)
endif()
