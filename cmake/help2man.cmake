# cmake -DHELP2MAN=<help2man> -DPROGRAM=<program> -DNAME=<one-line description>
#       -DOUTPUT=<page.1.gz> [-DSUBCOMMANDS=ON] -P help2man.cmake
# Writes the man page of PROGRAM from its own --help and --version (help2man), compressed as
# Debian installs man pages. With SUBCOMMANDS, the commands listed under "commands:" in the
# program's --help get a COMMANDS section with each one's `PROGRAM COMMAND --help`, so the page
# holds every option of every command and cannot drift from the program.
foreach(required IN ITEMS HELP2MAN PROGRAM NAME OUTPUT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "help2man.cmake: -D${required}=... is missing")
  endif()
endforeach()
# A Qt program prints its help without a display; XDG_RUNTIME_DIR silences Qt's warning.
set(ENV{QT_QPA_PLATFORM} offscreen)
string(REGEX REPLACE "\\.gz$" "" page "${OUTPUT}")
set(include_file "${page}.h2m")
set(include_option "")
set(ENV{XDG_RUNTIME_DIR} "${page}.runtime")
file(MAKE_DIRECTORY "$ENV{XDG_RUNTIME_DIR}")
file(CHMOD "$ENV{XDG_RUNTIME_DIR}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# roff: a backslash is \e, and a line starting with . or ' would be read as a request.
function(roff_literal text out_var)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

if(SUBCOMMANDS)
  execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --help failed (exit ${rc})")
  endif()
  if(NOT help MATCHES "\ncommands:\n(.*)")
    message(FATAL_ERROR "${PROGRAM} --help lists no 'commands:'")
  endif()
  string(REGEX MATCHALL "\n  [a-z][a-z-]*  " commands "\n${CMAKE_MATCH_1}")
  set(section "[COMMANDS]\n")
  foreach(command IN LISTS commands)
    string(STRIP "${command}" command)
    execute_process(COMMAND "${PROGRAM}" ${command} --help OUTPUT_VARIABLE command_help
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${command} --help failed (exit ${rc})")
    endif()
    roff_literal("${command_help}" command_help)
    string(APPEND section ".SS ${command}\n.nf\n${command_help}.fi\n")
  endforeach()
  file(WRITE "${include_file}" "${section}")
  set(include_option "--include=${include_file}")
endif()

execute_process(
  COMMAND "${HELP2MAN}" --no-info --section=1 "--name=${NAME}" ${include_option}
          "--output=${page}" "${PROGRAM}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM} (exit ${rc})")
endif()
# -n: no time stamp or name in the archive, so the same page gives the same bytes.
execute_process(COMMAND gzip -9nf "${page}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${page} (exit ${rc})")
endif()
file(REMOVE "${include_file}")
file(REMOVE_RECURSE "$ENV{XDG_RUNTIME_DIR}")
