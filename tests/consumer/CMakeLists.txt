# SPDX-License-Identifier: GPL-3.0-or-later
# install_consumer: installs this build into a scratch prefix, then configures, builds and runs
# tests/consumer/project against it, the way a library user would (find_package(smoothsketch)).
# Sanitizer and fuzzer builds instrument the library with flags a plain consumer lacks.
if(SMOOTHSKETCH_SANITIZE OR SMOOTHSKETCH_FUZZ)
  return()
endif()
set(work ${CMAKE_BINARY_DIR}/consumer)
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${work}
          -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER} -DSKETCH=${PROJECT_SOURCE_DIR}/examples/bean.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
# It installs from the build tree and compiles: keep it away from the other heavy tests.
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
