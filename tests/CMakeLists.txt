# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per stage directory; tests/data holds shared inputs.
set(SMOOTHSKETCH_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The project's shared reference folder")
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(stage ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${stage} ${sources})
      target_include_directories(test_${stage} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${stage} PRIVATE smoothsketch_lib GTest::gtest GTest::gtest_main smoothsketch_warnings)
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
