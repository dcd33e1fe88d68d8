# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(smoothsketch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

# The library alone needs CGAL, Eigen, nlohmann-json, pugixml and TinyGLTF; every other
# dependency belongs to one of these options.
option(SMOOTHSKETCH_PNG "PNG output of render_png / `smoothsketch render` (libpng)" ON)
option(SMOOTHSKETCH_CLI "Build the command-line tool (CLI11)" ON)
option(SMOOTHSKETCH_SERVER "Build the web server, smoothsketch-serve (CLI11, cpp-httplib)" ON)
option(SMOOTHSKETCH_WEB "Build the web app (needs node and npm)" ON)
option(SMOOTHSKETCH_TESTS "Build the tests (GoogleTest; needs the CLI, the server and PNG)" ON)
option(SMOOTHSKETCH_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(SMOOTHSKETCH_SANITIZE "Build with ASan+UBSan" OFF)
option(SMOOTHSKETCH_FUZZ "Build libFuzzer harnesses (clang)" OFF)
option(SMOOTHSKETCH_PYTHON "Build the Python package's extension module (nanobind; `pip install .` turns it on)" OFF)
if(SMOOTHSKETCH_TESTS AND NOT (SMOOTHSKETCH_CLI AND SMOOTHSKETCH_SERVER AND SMOOTHSKETCH_PNG))
  message(FATAL_ERROR "SMOOTHSKETCH_TESTS needs SMOOTHSKETCH_CLI, SMOOTHSKETCH_SERVER and SMOOTHSKETCH_PNG")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(SMOOTHSKETCH_SANITIZE)
  # vptr off: UBSan's vptr check misfires inside CGAL's Arrangement_2 iterators (a downcast
  # of In_place_list nodes), which would stop every run that builds an arrangement.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
find_package(TinyGLTF REQUIRED)
if(SMOOTHSKETCH_PNG)
  find_package(PNG REQUIRED)
endif()
if(SMOOTHSKETCH_CLI OR SMOOTHSKETCH_SERVER)
  find_package(CLI11 REQUIRED)
endif()
if(SMOOTHSKETCH_SERVER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()

# Warnings for our own code only (library headers are system headers).
add_library(smoothsketch_warnings INTERFACE)
target_compile_options(smoothsketch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
# Clang only (GCC has no -Wcomma): a comma operator used to chain statements hides what a
# missing brace would otherwise show.
target_compile_options(smoothsketch_warnings INTERFACE $<$<CXX_COMPILER_ID:Clang>:-Wcomma>)

# One static library per pipeline stage, so a stage builds and tests alone and CGAL's heavy
# headers stay in the few stages that need them.
function(smoothsketch_stage name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(sources)
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB dir_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(smoothsketch_${name} STATIC ${sources})
  add_library(smoothsketch::${name} ALIAS smoothsketch_${name})
  # The stages link into shared objects too (the Python module, a user's plug-in). Every build
  # compiles them alike, so the Python package's build reuses this build's ccache entries. No
  # semantic interposition: PIC code then inlines and calls as directly as an executable's.
  set_target_properties(smoothsketch_${name} PROPERTIES EXPORT_NAME ${name}
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_options(smoothsketch_${name} PRIVATE -fno-semantic-interposition)
  target_include_directories(smoothsketch_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(smoothsketch_${name} PUBLIC ${ARG_DEPS}
    PRIVATE $<BUILD_INTERFACE:smoothsketch_warnings>)
  target_compile_definitions(smoothsketch_${name} PRIVATE SMOOTHSKETCH_VERSION="${PROJECT_VERSION}")
  list(APPEND SMOOTHSKETCH_STAGES smoothsketch_${name})
  set(SMOOTHSKETCH_STAGES ${SMOOTHSKETCH_STAGES} PARENT_SCOPE)
endfunction()

smoothsketch_stage(core       DIRS core       DEPS nlohmann_json::nlohmann_json)
# A stage includes its own internal headers by relative path; internals several stages use (the
# segment grid) live in core, whose folder is on the include path of the stages that link it.
target_include_directories(smoothsketch_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/core>)
smoothsketch_stage(sketch     DIRS sketch     DEPS smoothsketch_core pugixml::pugixml Eigen3::Eigen)
# The planar arrangement of the completed curves, which the labeling and the paneling share.
smoothsketch_stage(arrangement DIRS arrangement DEPS smoothsketch_core CGAL::CGAL)
smoothsketch_stage(panels     DIRS panels     DEPS smoothsketch_arrangement)
smoothsketch_stage(labeling   DIRS labeling   DEPS smoothsketch_arrangement)
smoothsketch_stage(completion DIRS completion DEPS smoothsketch_sketch smoothsketch_labeling)
smoothsketch_stage(embedding  DIRS embedding  DEPS smoothsketch_panels smoothsketch_sketch CGAL::CGAL Eigen3::Eigen)
# The exact self-intersection test: the surface stage mends with it, the fit report counts with it.
smoothsketch_stage(intersections DIRS intersections DEPS smoothsketch_core CGAL::CGAL)
smoothsketch_stage(surface    DIRS surface    DEPS smoothsketch_embedding smoothsketch_intersections CGAL::CGAL Eigen3::Eigen)
smoothsketch_stage(io         DIRS io         DEPS smoothsketch_core TinyGLTF::TinyGLTF)
set(png_dep $<$<BOOL:${SMOOTHSKETCH_PNG}>:PNG::PNG>)
smoothsketch_stage(eval       DIRS eval       DEPS smoothsketch_sketch smoothsketch_io smoothsketch_intersections CGAL::CGAL ${png_dep})
if(NOT SMOOTHSKETCH_PNG)
  target_compile_definitions(smoothsketch_eval PRIVATE SMOOTHSKETCH_NO_PNG)
endif()
smoothsketch_stage(pipeline   DIRS pipeline   DEPS smoothsketch_completion smoothsketch_surface)

# The whole library: smoothsketch::smoothsketch, in this build and in the installed package.
add_library(smoothsketch_lib INTERFACE)
add_library(smoothsketch::smoothsketch ALIAS smoothsketch_lib)
set_target_properties(smoothsketch_lib PROPERTIES EXPORT_NAME smoothsketch)
target_link_libraries(smoothsketch_lib INTERFACE smoothsketch_pipeline smoothsketch_io smoothsketch_eval)

include(cmake/install.cmake)

add_subdirectory(apps)
if(SMOOTHSKETCH_PYTHON)
  add_subdirectory(python)  # the extension module of the Python package (pyproject.toml)
endif()

if(SMOOTHSKETCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/consumer)  # builds a project against the installed package
  add_subdirectory(tests/docs)  # the docs' stated defaults and limits against the code
  add_subdirectory(tests/web)  # node tests of the server and the web app (no C++)
  add_subdirectory(tests/python)  # `pip install .` in a virtual environment, then pytest
endif()
if(SMOOTHSKETCH_BENCH)
  add_subdirectory(bench)
endif()
if(SMOOTHSKETCH_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(blender)  # the Blender add-on (a zip) and its headless test
