include(CMakePackageConfigHelpers)
# Every stage library and the interface over them, exported as helicoseir::<stage> and helicoseir::helicoseir;
# each stage's headers under include/helicoseir/<stage>, where an installed consumer includes them as
# "<stage>/Header.hpp" (the interface directory of every stage is include/helicoseir).
install(TARGETS ${helicoseir_stage_targets} helicoseir_lib EXPORT helicoseirTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(stage IN LISTS HELICOSEIR_STAGES)
  install(DIRECTORY src/${stage}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/helicoseir/${stage}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS helicoseir RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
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
