# amos_common: what every module may use and that knows nothing of robots (where the data
# files are; the dirty-build refusal and relative paths of results, common/Provenance.h). Plain
# C++17, no dependencies.
add_library(amos_common STATIC DataDir.cpp Provenance.cpp)
target_include_directories(amos_common PUBLIC ${CMAKE_SOURCE_DIR})
set_target_properties(amos_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(amos_common PRIVATE AMOS_SOURCE_DATA_DIR="${AMOS_DATA_DIR}"
                                             AMOS_INSTALL_DATA_SUBDIR="${AMOS_INSTALL_DATA_SUBDIR}")
