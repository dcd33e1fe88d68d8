# SPDX-License-Identifier: GPL-3.0-or-later
# python_package: `pip install .` into a fresh virtual environment, then the pytest suite. The
# package's build compiles the library's stages with this build's compiler and flags, so it
# takes them from ccache. Not in sanitizer builds: the package is built without sanitizers.
if(SMOOTHSKETCH_SANITIZE)
  return()
endif()
add_test(NAME python_package
         COMMAND ${CMAKE_COMMAND} -E env SMOOTHSKETCH_CXX=${CMAKE_CXX_COMPILER}
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_tests.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package)
# A build that misses ccache compiles the library again: minutes on 2 cores.
set_tests_properties(python_package PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77
                     FIXTURES_SETUP python_venv)
