# Install rules: headers, the exported target orient::orient, a package config with version file,
# and a pkg-config file, so find_package(orient CONFIG) and pkg-config both work after cmake --install.
include(CMakePackageConfigHelpers)

install(DIRECTORY include/orient DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS orient EXPORT orientTargets)
install(EXPORT orientTargets NAMESPACE orient:: FILE orientTargets.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/orientConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/orientConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)
# Header-only: the version file must not pin the consumer's pointer size.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/orientConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orientConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/orientConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)

configure_file(${CMAKE_CURRENT_LIST_DIR}/orient.pc.in ${CMAKE_CURRENT_BINARY_DIR}/orient.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orient.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# The licence and the change log go with every install and package (share/doc/orient).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
