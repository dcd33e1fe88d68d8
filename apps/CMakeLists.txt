# SPDX-License-Identifier: GPL-3.0-or-later
if(SMOOTHSKETCH_CLI)
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(smoothsketch_cli ${cli_sources})
  set_target_properties(smoothsketch_cli PROPERTIES OUTPUT_NAME smoothsketch)
  target_include_directories(smoothsketch_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(smoothsketch_cli PRIVATE smoothsketch_lib CLI11::CLI11 smoothsketch_warnings)
  target_compile_definitions(smoothsketch_cli PRIVATE SMOOTHSKETCH_VERSION="${PROJECT_VERSION}"
    SMOOTHSKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  install(TARGETS smoothsketch_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The web server is its own executable beside the CLI (`smoothsketch serve` runs it): the CLI
# then loads no HTTP stack. Building the CLI alone does not build it.
if(SMOOTHSKETCH_SERVER)
  file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp)
  add_executable(smoothsketch_serve ${server_sources})
  set_target_properties(smoothsketch_serve PROPERTIES OUTPUT_NAME smoothsketch-serve)
  target_include_directories(smoothsketch_serve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(smoothsketch_serve PRIVATE smoothsketch_lib CLI11::CLI11 PkgConfig::HTTPLIB smoothsketch_warnings)
  target_compile_definitions(smoothsketch_serve PRIVATE SMOOTHSKETCH_VERSION="${PROJECT_VERSION}")
  install(TARGETS smoothsketch_serve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The web app's bundle lives next to the executable (see apps/server/web_root.hpp).
  set(SMOOTHSKETCH_WEB_OUT ${CMAKE_CURRENT_BINARY_DIR}/smoothsketch-web)
  add_subdirectory(web)
endif()
