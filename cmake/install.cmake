# SPDX-License-Identifier: GPL-3.0-or-later
# `cmake --install`: the public headers, the stage libraries and a package config, so that a
# project can `find_package(smoothsketch)` and link `smoothsketch::smoothsketch`.
include(CMakePackageConfigHelpers)
set(SMOOTHSKETCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/smoothsketch)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/smoothsketch
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(TARGETS ${SMOOTHSKETCH_STAGES} smoothsketch_lib EXPORT smoothsketchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT smoothsketchTargets NAMESPACE smoothsketch:: DESTINATION ${SMOOTHSKETCH_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/smoothsketchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/smoothsketchConfig.cmake INSTALL_DESTINATION ${SMOOTHSKETCH_CMAKE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/smoothsketchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/smoothsketchConfig.cmake
              ${PROJECT_BINARY_DIR}/smoothsketchConfigVersion.cmake
        DESTINATION ${SMOOTHSKETCH_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/smoothsketch)
