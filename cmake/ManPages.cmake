# Run at build time (cmake -P): man pages from the --help texts with help2man, amos.1 and
# one amos-NAME.1 per subcommand listed by `amos --help`, into DIR.
# help2man takes the page's title and the NAME line's first word from the version string's
# first word, so each subcommand's page gets "amos-NAME VERSION" there (title AMOS-NAME(1),
# NAME "amos-NAME - SUMMARY"); --source keeps amos's own version in the footer.
execute_process(COMMAND "${AMOS}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "amos --help failed")
endif()
execute_process(COMMAND "${AMOS}" --version OUTPUT_VARIABLE version RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR NOT version MATCHES "^amos (.+)$")
  message(FATAL_ERROR "amos --version failed or is not 'amos VERSION': '${version}'")
endif()
set(version_rest "${CMAKE_MATCH_1}")
file(MAKE_DIRECTORY "${DIR}")
file(GLOB old "${DIR}/*.1")
if(old)
  file(REMOVE ${old})
endif()
execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --source "${version}"
                        --name "adaptive obstacle negotiation of the hexapod AMOS II, on Simbody"
                        --output "${DIR}/amos.1" "${AMOS}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed for amos")
endif()
string(REPLACE "\n" ";" lines "${help}")
foreach(line ${lines})
  if(line MATCHES "^  ([a-z][a-z-]+)  +(.+)$")
    set(sub "${CMAKE_MATCH_1}")
    execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --name "${CMAKE_MATCH_2}"
                            --help-option "${sub} --help" --version-string "amos-${sub} ${version_rest}"
                            --source "${version}" --output "${DIR}/amos-${sub}.1" "${AMOS}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "help2man failed for amos ${sub}")
    endif()
  endif()
endforeach()
file(WRITE "${DIR}/stamp" "")
