# `cmake --install` and the Debian package (CPack DEB): amos in bin/, its one shared
# library in lib/amos (found through the executable's RUNPATH), the data files in
# share/amos (common/DataDir.h finds them there), man pages made by help2man from the
# --help texts, and the docs.
include(GNUInstallDirs)
if(NOT TARGET amos)
  return()
endif()

set_target_properties(amos PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}/amos")
install(TARGETS amos RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS amos_energetics LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/amos)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION ${AMOS_INSTALL_DATA_SUBDIR})
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Man pages amos.1 and amos-NAME.1 (one per subcommand), made by help2man from the --help
# texts at build time (cmake/ManPages.cmake), when help2man is there.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_dir ${CMAKE_BINARY_DIR}/man)
  add_custom_command(OUTPUT ${man_dir}/stamp
    COMMAND ${CMAKE_COMMAND} -DAMOS=$<TARGET_FILE:amos> -DHELP2MAN=${HELP2MAN} -DDIR=${man_dir}
            -P ${CMAKE_SOURCE_DIR}/cmake/ManPages.cmake
    DEPENDS amos ${CMAKE_SOURCE_DIR}/cmake/ManPages.cmake VERBATIM)
  add_custom_target(amos_man ALL DEPENDS ${man_dir}/stamp)
  install(DIRECTORY ${man_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
else()
  message(STATUS "help2man not found: no man pages (install help2man for them)")
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME amos)
set(CPACK_PACKAGE_VENDOR "amos developers")
set(CPACK_PACKAGE_CONTACT "amos developers <amos@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "AMOS II hexapod obstacle negotiation study on Simbody: model, neural control, energy, experiments, reports")
set(CPACK_PACKAGE_INSTALL_DIRECTORY amos)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Runtime libraries (Simbody, Boost.Program_options, ...) from dpkg-shlibdeps; gnuplot draws
# the report figures.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox | gnuplot")
include(CPack)
