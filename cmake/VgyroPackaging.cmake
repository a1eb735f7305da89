# The Debian package (CPack, DEB generator): `cpack -G DEB` in the build folder, or
# scripts/package, makes vgyro_<version>_amd64.deb of what `cmake --install` installs: the
# programs, the desktop entry and icon, the man pages, and Qwt in /usr/lib/vgyro when it is a
# private build (app/gui/CMakeLists.txt). Its dependencies come from dpkg-shlibdeps, which
# reads the programs' and the private Qwt's ELF NEEDED entries, so they follow the libraries
# actually linked (Qt 6, matio, ...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vgyro)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "vgyro fuses the rates of an array of MEMS gyroscopes into one rate with the direct and the\n"
    "differencing Kalman models, and tunes, compares and exports the results. It holds the\n"
    "desktop application (vgyro) and the command-line tool (vgyro-cli).")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGE_CONTACT "vgyro developers <vgyro@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Symbols out, as Debian ships programs; the release build keeps them in build/release.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The private Qwt is part of this package: dpkg-shlibdeps resolves it there, and takes the
# dependencies of Qwt itself (Qt 6 Svg, ...) from it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS usr/lib/vgyro) # in the staging root
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
# The plugins Qt loads at run time come with the libraries linked: the xcb platform with
# libqt6gui6, the SVG icon engine with libqt6svg6.
include(CPack)
