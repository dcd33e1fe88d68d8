# SPDX-License-Identifier: GPL-3.0-or-later
# The Python package's extension module, smoothsketch._core (nanobind), over the library.
# `pip install .` (pyproject.toml) builds it and installs it, with python/smoothsketch, as the
# component "python"; nothing else of the project goes into the wheel.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_ROOT)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
endif()
find_package(nanobind CONFIG REQUIRED)  # the floor is pyproject.toml's

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(_core NB_STATIC ${python_sources})
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_core PRIVATE smoothsketch_lib)
# The project's warnings but -Wpedantic, which nanobind's own headers do not pass.
target_compile_options(_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(_core PRIVATE SMOOTHSKETCH_VERSION="${PROJECT_VERSION}")
install(TARGETS _core LIBRARY DESTINATION smoothsketch COMPONENT python)

# Type stubs of the extension module, from its signatures (nanobind's stubgen).
nanobind_add_stub(_core_stub MODULE _core OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi
                  PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION smoothsketch COMPONENT python)
