# SPDX-License-Identifier: GPL-3.0-or-later
# python_package: `pip install .` into a fresh virtual environment, then the pytest suite.
# Its build of the library's stages hits ccache (same flags as this build's).
add_test(NAME python_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_tests.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package)
set_tests_properties(python_package PROPERTIES TIMEOUT 900)
