# Install rules: the CLI, both libraries, the three headers, qtmesh.pc, the CMake package
# (find_package(qtmesh) -> qtmesh::qtmesh, qtmesh::qtmesh_static), the man page.
include(CMakePackageConfigHelpers)
set(QTM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/qtmesh)

install(TARGETS qtmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS qtmesh_static qtmesh_shared EXPORT qtmeshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/qtmesh.h ${PROJECT_SOURCE_DIR}/include/qtmesh_io.h
              ${PROJECT_SOURCE_DIR}/include/qtmesh_check.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_file(${PROJECT_SOURCE_DIR}/man/qtmesh.1.in ${PROJECT_BINARY_DIR}/qtmesh.1 @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/qtmesh.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The CMake package: imported targets relative to where they are installed.
install(EXPORT qtmeshTargets NAMESPACE qtmesh:: DESTINATION ${QTM_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/qtmeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/qtmeshConfig.cmake INSTALL_DESTINATION ${QTM_CMAKE_DIR})
# Before 1.0 a minor release may change the API: only the same MAJOR.MINOR matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/qtmeshConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/qtmeshConfig.cmake ${PROJECT_BINARY_DIR}/qtmeshConfigVersion.cmake
        DESTINATION ${QTM_CMAKE_DIR})

# qtmesh.pc names the prefix it is installed to, which `cmake --install --prefix P`
# chooses only at install time: the version and directories are filled in now, the
# prefix by the install step (the @QTM_PC_PREFIX@ placeholder survives the first pass).
foreach(_qtm_dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_qtm_dir}}")
    set(QTM_PC_${_qtm_dir} "${CMAKE_INSTALL_${_qtm_dir}}")
  else()
    set(QTM_PC_${_qtm_dir} "\${prefix}/${CMAKE_INSTALL_${_qtm_dir}}")
  endif()
endforeach()
set(QTM_PC_PREFIX "@QTM_PC_PREFIX@")
configure_file(${PROJECT_SOURCE_DIR}/cmake/qtmesh.pc.in ${PROJECT_BINARY_DIR}/qtmesh.pc.stage @ONLY)
install(CODE "set(QTM_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  configure_file(\"${PROJECT_BINARY_DIR}/qtmesh.pc.stage\" \"${PROJECT_BINARY_DIR}/qtmesh.pc\" @ONLY)")
install(FILES ${PROJECT_BINARY_DIR}/qtmesh.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
