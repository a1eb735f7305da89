# vgyro: the desktop application. Only main() lives here; everything else is vgyro::ui.
set(CMAKE_AUTORCC ON)
add_executable(vgyro main.cpp "${PROJECT_SOURCE_DIR}/resources/vgyro.qrc")
target_link_libraries(vgyro PRIVATE vgyro::ui vgyro_build_options)
install(TARGETS vgyro RUNTIME DESTINATION bin)
install(FILES "${PROJECT_SOURCE_DIR}/resources/vgyro.desktop" DESTINATION share/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/vgyro.svg"
        DESTINATION share/icons/hicolor/scalable/apps)
