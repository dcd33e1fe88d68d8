# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses (clang only). Configure a separate build dir, e.g.
#   cmake -B build-fuzz -DSMOOTHSKETCH_FUZZ=ON -DSMOOTHSKETCH_SANITIZE=ON -DCMAKE_CXX_COMPILER=clang++ \
#         -DSMOOTHSKETCH_TESTS=OFF -DSMOOTHSKETCH_BENCH=OFF
# scripts/fuzz.sh does this and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SMOOTHSKETCH_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback for the whole library, not only the harness.
foreach(stage core sketch panels labeling completion embedding intersections surface io eval pipeline)
  target_compile_options(smoothsketch_${stage} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# The readers' harnesses need only the sketch stage, so they build (and fuzz) on their own.
set(fuzz_json_reader_libs smoothsketch_sketch)
set(fuzz_svg_reader_libs smoothsketch_sketch)
set(fuzz_pipeline_libs smoothsketch_lib)
foreach(target json_reader svg_reader pipeline)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_libs} smoothsketch_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The web API's handlers, without HTTP (the server's own sources; no cpp-httplib needed).
add_executable(fuzz_api fuzz_api.cpp ${PROJECT_SOURCE_DIR}/apps/server/api.cpp
  ${PROJECT_SOURCE_DIR}/apps/server/report.cpp)
target_include_directories(fuzz_api PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_api PRIVATE smoothsketch_lib smoothsketch_warnings)
target_compile_options(fuzz_api PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_api PRIVATE -fsanitize=fuzzer)
