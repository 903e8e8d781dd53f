# Run at build time (cmake -P): man pages from the --help texts with help2man, amos.1 and
# one amos-NAME.1 per subcommand listed by `amos --help`, into DIR.
execute_process(COMMAND "${AMOS}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "amos --help failed")
endif()
file(MAKE_DIRECTORY "${DIR}")
file(GLOB old "${DIR}/*.1")
if(old)
  file(REMOVE ${old})
endif()
execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr
                        --name "adaptive obstacle negotiation of the hexapod AMOS II, on Simbody"
                        --output "${DIR}/amos.1" "${AMOS}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed for amos")
endif()
string(REPLACE "\n" ";" lines "${help}")
foreach(line ${lines})
  if(line MATCHES "^  ([a-z][a-z-]+) +(.+)$")
    set(sub "${CMAKE_MATCH_1}")
    execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --name "amos ${sub}: ${CMAKE_MATCH_2}"
                            --help-option "${sub} --help" --version-option "--version"
                            --output "${DIR}/amos-${sub}.1" "${AMOS}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "help2man failed for amos ${sub}")
    endif()
  endif()
endforeach()
file(WRITE "${DIR}/stamp" "")
