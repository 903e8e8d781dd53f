# Every JSON format amos writes, checked against its schema in docs/schemas/: real amos
# commands (short trials, a one-run grid, the emulator) run by check_outputs.py, one test
# per group so that ctest -j spreads them. python3-jsonschema is a dependency
# (scripts/install-deps.sh), so a missing validator fails these tests rather than skipping.
find_package(Python3 COMPONENTS Interpreter)
set(_groups trial learn run studies calibrate bridge report negative)
foreach(group IN LISTS _groups)
  if(Python3_Interpreter_FOUND)
    add_test(NAME Schemas.${group}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py $<TARGET_FILE:amos>
                     ${CMAKE_SOURCE_DIR}/docs/schemas ${group})
  else()
    add_test(NAME Schemas.${group}
             COMMAND sh -c "echo 'Schemas.${group}: python3 not found; run scripts/install-deps.sh' >&2; exit 1")
  endif()
  set_tests_properties(Schemas.${group} PROPERTIES TIMEOUT 120 LABELS schemas)
endforeach()
