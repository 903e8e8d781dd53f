# Every JSON format amos writes, checked against its schema in docs/schemas/: real amos
# commands (short trials, a one-run grid, the emulator) run by check_outputs.py, one test
# per group so that ctest -j spreads them. python3-jsonschema is a dependency
# (scripts/install-deps.sh), so a missing validator fails these tests rather than skipping.
find_package(Python3 COMPONENTS Interpreter)
# The interpreter on PATH (e.g. a pyenv one) may lack the module that Debian's python3-jsonschema
# gives /usr/bin/python3: take the first candidate that imports it.
set(_schema_python "")
foreach(candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
  if(candidate AND EXISTS "${candidate}" AND NOT _schema_python)
    execute_process(COMMAND "${candidate}" -c "import jsonschema" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_schema_python "${candidate}")
    endif()
  endif()
endforeach()
if(NOT _schema_python AND Python3_Interpreter_FOUND)
  set(_schema_python "${Python3_EXECUTABLE}")  # its tests then fail, saying what is missing
endif()
set(_groups trial learn run studies calibrate bridge report negative)
foreach(group IN LISTS _groups)
  if(_schema_python)
    add_test(NAME Schemas.${group}
             COMMAND ${_schema_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py $<TARGET_FILE:amos>
                     ${CMAKE_SOURCE_DIR}/docs/schemas ${group})
  else()
    add_test(NAME Schemas.${group}
             COMMAND sh -c "echo 'Schemas.${group}: python3 not found; run scripts/install-deps.sh' >&2; exit 1")
  endif()
  set_tests_properties(Schemas.${group} PROPERTIES TIMEOUT 120 LABELS schemas SKIP_RETURN_CODE 77)
endforeach()
