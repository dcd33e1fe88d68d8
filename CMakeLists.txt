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

option(SMOOTHSKETCH_TESTS "Build the tests" ON)
option(SMOOTHSKETCH_BENCH "Build the benchmarks" ON)
option(SMOOTHSKETCH_SANITIZE "Build with ASan+UBSan" OFF)
option(SMOOTHSKETCH_FUZZ "Build libFuzzer harnesses (clang)" OFF)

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
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)

# Warnings for our own code only (library headers are system headers).
add_library(smoothsketch_warnings INTERFACE)
target_compile_options(smoothsketch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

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
  target_include_directories(smoothsketch_${name}
    PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(smoothsketch_${name} PUBLIC ${ARG_DEPS} PRIVATE smoothsketch_warnings)
  target_compile_definitions(smoothsketch_${name} PRIVATE SMOOTHSKETCH_VERSION="${PROJECT_VERSION}")
endfunction()

smoothsketch_stage(core       DIRS core       DEPS nlohmann_json::nlohmann_json)
smoothsketch_stage(sketch     DIRS sketch     DEPS smoothsketch_core PkgConfig::PUGIXML)
smoothsketch_stage(panels     DIRS panels     DEPS smoothsketch_core CGAL::CGAL)
smoothsketch_stage(labeling   DIRS labeling   DEPS smoothsketch_core)
smoothsketch_stage(completion DIRS completion DEPS smoothsketch_sketch smoothsketch_labeling smoothsketch_panels)
smoothsketch_stage(embedding  DIRS embedding  DEPS smoothsketch_panels smoothsketch_sketch CGAL::CGAL Eigen3::Eigen)
smoothsketch_stage(surface    DIRS surface    DEPS smoothsketch_embedding CGAL::CGAL Eigen3::Eigen)
smoothsketch_stage(io         DIRS io         DEPS smoothsketch_core smoothsketch_sketch smoothsketch_labeling smoothsketch_completion TinyGLTF::TinyGLTF)
smoothsketch_stage(eval       DIRS eval       DEPS smoothsketch_sketch smoothsketch_io CGAL::CGAL PNG::PNG)
smoothsketch_stage(pipeline   DIRS pipeline   DEPS smoothsketch_completion smoothsketch_surface smoothsketch_io smoothsketch_eval)

add_library(smoothsketch_lib INTERFACE)
target_link_libraries(smoothsketch_lib INTERFACE smoothsketch_pipeline)

add_subdirectory(apps)

if(SMOOTHSKETCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/web)  # node tests of the server and the web app (no C++)
endif()
if(SMOOTHSKETCH_BENCH)
  add_subdirectory(bench)
endif()
if(SMOOTHSKETCH_FUZZ)
  add_subdirectory(fuzz)
endif()
