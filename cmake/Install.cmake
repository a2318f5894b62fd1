include(CMakePackageConfigHelpers)
install(TARGETS helicoseir_lib EXPORT helicoseirTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS helicoseir RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/helicoseir
  FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE)
install(EXPORT helicoseirTargets NAMESPACE helicoseir::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/helicoseir)
configure_package_config_file(cmake/helicoseirConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/helicoseirConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/helicoseir)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/helicoseirConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/helicoseirConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/helicoseirConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/helicoseir)
