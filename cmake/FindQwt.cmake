# FindQwt
# -------
# Finds Qwt (Qt Widgets for Technical Applications) built for Qt 6.
#
# Imported target:
#   Qwt::Qwt          the Qwt shared library, with its include directory and its Qt 6
#                     dependencies (Widgets, Svg, PrintSupport, Concurrent) attached.
#
# Result variables:
#   Qwt_FOUND         true when a usable Qwt for Qt 6 was found
#   Qwt_VERSION       e.g. 6.3.0, read from qwt_global.h (QWT_VERSION_STR)
#   Qwt_INCLUDE_DIR   the directory holding qwt_global.h
#   Qwt_LIBRARY       the full path of the library
#   Qwt_LIBRARY_DIR   the directory of the library
#
# Searched, in this order: Qwt_ROOT / QWT_ROOT (CMake variable or environment), the
# Debian/Ubuntu/Fedora distribution names (library qwt-qt6, headers in include/qwt-qt6,
# include/qt6/qwt, ...), then the default prefix of Qwt's own qmake build, /usr/local/qwt-<v>
# (scripts/install-deps builds 6.3.0 there).
#
# A Qwt built for Qt 5 is refused: it would load Qt 5 and Qt 6 into one process. The library
# is checked by its ELF NEEDED entries (readelf), or by scanning it for libQt5Core/libQt6Core.
#
# The library directory of a private build is usually not on the loader path. The target
# carries the library's full path, so CMake puts its directory into the build-tree RUNPATH of
# every executable linking Qwt::Qwt; the top-level CMAKE_INSTALL_RPATH_USE_LINK_PATH carries
# it into installed programs.

include(FindPackageHandleStandardArgs)

set(_qwt_hints "")
foreach(_qwt_root IN ITEMS "${Qwt_ROOT}" "${QWT_ROOT}" "$ENV{Qwt_ROOT}" "$ENV{QWT_ROOT}")
  if(_qwt_root)
    list(APPEND _qwt_hints "${_qwt_root}")
  endif()
endforeach()

# Qwt's own qmake install prefixes, newest first.
file(GLOB _qwt_local_prefixes LIST_DIRECTORIES true "/usr/local/qwt-6.*" "/opt/qwt-6.*")
list(SORT _qwt_local_prefixes COMPARE NATURAL ORDER DESCENDING)

# An explicit Qwt_ROOT wins over everything else, whatever the library is called there.
if(_qwt_hints)
  find_library(Qwt_LIBRARY
    NAMES qwt-qt6 qwt6-qt6 qwt NAMES_PER_DIR
    PATHS ${_qwt_hints}
    PATH_SUFFIXES lib lib64 "lib/${CMAKE_LIBRARY_ARCHITECTURE}" lib/qt6/lib
    NO_DEFAULT_PATH
    DOC "Qwt library built for Qt 6")
endif()
# Otherwise the distribution names come first: a Qt 6 build installed next to a Qt 5 one is called
# qwt-qt6 (Debian, Fedora, Arch, openSUSE) while plain "qwt" may well be the Qt 5 build.
find_library(Qwt_LIBRARY
  NAMES qwt-qt6 qwt6-qt6 qwt
  HINTS ${_qwt_hints} ${_qwt_local_prefixes}
  PATH_SUFFIXES lib lib64 lib/qt6/lib
  DOC "Qwt library built for Qt 6")

# Look for the headers next to the library first, so a library and headers of different
# installations are not paired up.
set(_qwt_include_hints ${_qwt_hints})
if(Qwt_LIBRARY)
  get_filename_component(_qwt_libdir "${Qwt_LIBRARY}" DIRECTORY)
  get_filename_component(_qwt_prefix "${_qwt_libdir}" DIRECTORY)
  get_filename_component(_qwt_libdir_name "${_qwt_libdir}" NAME)
  if(NOT _qwt_libdir_name MATCHES "^lib(64)?$")
    get_filename_component(_qwt_prefix "${_qwt_prefix}" DIRECTORY) # lib/<multiarch>
  endif()
  list(PREPEND _qwt_include_hints "${_qwt_prefix}")
endif()
find_path(Qwt_INCLUDE_DIR
  NAMES qwt_global.h
  HINTS ${_qwt_include_hints} ${_qwt_local_prefixes}
  PATH_SUFFIXES include/qwt-qt6 include/qt6/qwt include/qwt6-qt6 include/qwt6 include/qwt include
                qwt-qt6 qt6/qwt qwt6-qt6 qwt6 qwt
  DOC "Directory holding qwt_global.h")

unset(Qwt_VERSION)
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
       REGEX "^#[ \t]*define[ \t]+QWT_VERSION_STR[ \t]+\"[^\"]+\"")
  if(_qwt_version_line MATCHES "\"([0-9]+(\\.[0-9]+)*)[^\"]*\"")
    set(Qwt_VERSION "${CMAKE_MATCH_1}")
  endif()
endif()

# Which Qt does the library link? Empty when it cannot be told (e.g. a static archive).
function(_qwt_linked_qt_major library out_var)
  set(major "")
  if(CMAKE_READELF)
    set(readelf "${CMAKE_READELF}")
  else()
    find_program(Qwt_READELF_EXECUTABLE NAMES readelf DOC "readelf, to check which Qt Qwt links")
    mark_as_advanced(Qwt_READELF_EXECUTABLE)
    set(readelf "${Qwt_READELF_EXECUTABLE}")
  endif()
  if(readelf)
    execute_process(COMMAND "${readelf}" -d "${library}"
                    OUTPUT_VARIABLE dyn RESULT_VARIABLE rc ERROR_QUIET)
    if(rc EQUAL 0 AND dyn MATCHES "\\[libQt([0-9]+)Core\\.so")
      set(major "${CMAKE_MATCH_1}")
    endif()
  endif()
  if(major STREQUAL "")
    file(STRINGS "${library}" needed REGEX "libQt[0-9]+Core\\.so")
    if(needed MATCHES "libQt([0-9]+)Core\\.so")
      set(major "${CMAKE_MATCH_1}")
    endif()
  endif()
  set(${out_var} "${major}" PARENT_SCOPE)
endfunction()

set(_qwt_reason "")
set(_qwt_qt_major "")
if(Qwt_LIBRARY AND EXISTS "${Qwt_LIBRARY}")
  get_filename_component(_qwt_real "${Qwt_LIBRARY}" REALPATH)
  _qwt_linked_qt_major("${_qwt_real}" _qwt_qt_major)
  if(_qwt_qt_major STREQUAL "5")
    set(_qwt_message "Qwt at ${Qwt_LIBRARY} is built for Qt 5; vgyro needs Qwt built for Qt 6 (run scripts/install-deps)")
    # Forget the cached path, so the next configure searches again once Qwt is fixed.
    unset(Qwt_LIBRARY CACHE)
    unset(Qwt_INCLUDE_DIR CACHE)
    if(Qwt_FIND_REQUIRED)
      message(FATAL_ERROR "${_qwt_message}")
    elseif(NOT Qwt_FIND_QUIETLY)
      message(WARNING "${_qwt_message}")
    endif()
    # FPHSA re-splits its arguments at ';'.
    string(REPLACE ";" "," _qwt_reason "${_qwt_message}")
  elseif(NOT _qwt_qt_major STREQUAL "6" AND NOT _qwt_qt_major STREQUAL "")
    set(_qwt_reason "Qwt at ${Qwt_LIBRARY} links Qt ${_qwt_qt_major}, not Qt 6")
  elseif(_qwt_qt_major STREQUAL "" AND NOT Qwt_FIND_QUIETLY)
    message(WARNING "FindQwt: could not tell which Qt ${Qwt_LIBRARY} is built for; assuming Qt 6")
  endif()

  # Headers of one Qwt release with the library of another: refuse, the ABI differs.
  get_filename_component(_qwt_real_name "${_qwt_real}" NAME)
  if(Qwt_VERSION AND _qwt_real_name MATCHES "\\.so\\.([0-9]+)\\.([0-9]+)")
    set(_qwt_lib_mm "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
    string(REGEX MATCH "^[0-9]+\\.[0-9]+" _qwt_hdr_mm "${Qwt_VERSION}")
    if(NOT _qwt_lib_mm STREQUAL _qwt_hdr_mm)
      set(_qwt_reason "Qwt headers in ${Qwt_INCLUDE_DIR} are version ${Qwt_VERSION} but ${_qwt_real} is ${_qwt_lib_mm} (set Qwt_ROOT to one installation)")
    endif()
  endif()
endif()

# A plain variable (not cached): a failed check fails find_package with _qwt_reason.
if(_qwt_reason)
  set(Qwt_CHECKS_PASSED FALSE)
else()
  set(Qwt_CHECKS_PASSED TRUE)
endif()

find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR Qwt_CHECKS_PASSED
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE "${_qwt_reason}")

if(Qwt_FOUND)
  get_filename_component(Qwt_LIBRARY_DIR "${Qwt_LIBRARY}" DIRECTORY)
  if(NOT TARGET Qwt::Qwt)
    find_package(Qt6 QUIET REQUIRED COMPONENTS Widgets Svg PrintSupport Concurrent)
    if(Qwt_LIBRARY MATCHES "\\.a$")
      add_library(Qwt::Qwt STATIC IMPORTED)
    else()
      add_library(Qwt::Qwt SHARED IMPORTED)
    endif()
    # IMPORTED_LOCATION is the full path: CMake links it by path and adds its directory to
    # the build-tree RUNPATH, so programs run without LD_LIBRARY_PATH.
    set_target_properties(Qwt::Qwt PROPERTIES
      IMPORTED_LOCATION "${Qwt_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::Svg;Qt6::PrintSupport;Qt6::Concurrent")
  endif()
endif()

mark_as_advanced(Qwt_LIBRARY Qwt_INCLUDE_DIR)
unset(_qwt_hints)
unset(_qwt_include_hints)
unset(_qwt_local_prefixes)
unset(_qwt_reason)
unset(Qwt_CHECKS_PASSED)
