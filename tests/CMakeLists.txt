# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per stage directory; tests/data holds shared inputs. Each links its own stage
# and the stages its fixtures drive it with (test_libs_<dir>).
set(test_libs_core smoothsketch_core smoothsketch_intersections)
set(test_libs_sketch smoothsketch_sketch smoothsketch_pipeline)  # orientation by completion (pipeline stage)
set(test_libs_arrangement smoothsketch_arrangement)
set(test_libs_labeling smoothsketch_labeling)
set(test_libs_panels smoothsketch_panels)
set(test_libs_completion smoothsketch_completion smoothsketch_panels)
set(test_libs_embedding smoothsketch_embedding smoothsketch_pipeline)  # corpus embeddings via run_pipeline
set(test_libs_surface smoothsketch_surface smoothsketch_eval smoothsketch_io smoothsketch_pipeline)  # corpus folds via run_pipeline
set(test_libs_eval smoothsketch_eval smoothsketch_io smoothsketch_pipeline)
set(test_libs_pipeline smoothsketch_lib)
set(test_libs_robust smoothsketch_lib)
set(test_libs_cli smoothsketch_lib)  # runs the CLI and the fuzz targets' bodies
# Optional: a folder with the independent checker (tools/sketcheval); without it the live
# cross-check in test_eval is skipped (the figures it gave are stored in tests/data/eval).
set(SMOOTHSKETCH_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder with the independent checker (optional)")
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(stage ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      if(NOT DEFINED test_libs_${stage})
        message(FATAL_ERROR "tests/${stage}: set test_libs_${stage} (the stages it links) in ${CMAKE_CURRENT_LIST_FILE}")
      endif()
      add_executable(test_${stage} ${sources})
      # Tests of internals include their headers as "<stage>/<header>" from src/ (the stages
      # themselves do not have src/ on their include path).
      target_include_directories(test_${stage} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${stage} PRIVATE ${test_libs_${stage}} GTest::gtest GTest::gtest_main smoothsketch_warnings)
      target_compile_definitions(test_${stage} PRIVATE
        SMOOTHSKETCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
        SMOOTHSKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SMOOTHSKETCH_SHARED_DIR="${SMOOTHSKETCH_SHARED_DIR}"
        SMOOTHSKETCH_CLI="$<TARGET_FILE:smoothsketch_cli>")
      add_dependencies(test_${stage} smoothsketch_cli smoothsketch_serve)
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
    endif()
  endif()
endforeach()
