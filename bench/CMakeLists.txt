# SPDX-License-Identifier: GPL-3.0-or-later
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE smoothsketch_lib benchmark::benchmark benchmark::benchmark_main)
  # Benchmarks of internals include their headers as "<stage>/<header>" from src/.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE SMOOTHSKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
