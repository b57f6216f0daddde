# Installs the library, its headers and a CMake package so that consumers can write
# find_package(zmpkit) and link zmpkit::core (tests/find-package/ is such a consumer).
include(CMakePackageConfigHelpers)

set(zmpkit_installed_libraries zmpkit_core zmpkit_build_flags)
if(ZMPKIT_HAVE_GRAPHICS)
  list(APPEND zmpkit_installed_libraries zmpkit_render)
endif()
install(TARGETS ${zmpkit_installed_libraries} EXPORT zmpkitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS zmpkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lib/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT zmpkitTargets NAMESPACE zmpkit::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/zmpkit)

configure_package_config_file(cmake/zmpkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/zmpkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/zmpkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/zmpkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/zmpkitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/zmpkitConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/zmpkit)
