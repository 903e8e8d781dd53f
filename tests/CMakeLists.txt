include(GoogleTest)
# Each module's tests live in their own folder; tests/data holds reference rows
# copied from the study's vectors (tests never read ../shared).
set(AMOS_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(dir control energetics model bridge reports app)
  if(dir IN_LIST AMOS_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
