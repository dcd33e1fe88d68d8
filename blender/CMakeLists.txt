# SPDX-License-Identifier: GPL-3.0-or-later
# The Blender add-on: a zip to install from Blender's preferences, and a headless test of it.
set(addon_zip ${CMAKE_CURRENT_BINARY_DIR}/smoothsketch_addon.zip)
file(GLOB addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smoothsketch_addon/*.py)
add_custom_command(
  OUTPUT ${addon_zip}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${addon_zip} --format=zip smoothsketch_addon/__init__.py
          smoothsketch_addon/bridge.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${addon_sources}
  COMMENT "Packing the Blender add-on")
add_custom_target(blender_addon ALL DEPENDS ${addon_zip})

find_program(BLENDER_EXECUTABLE blender)
if(SMOOTHSKETCH_TESTS AND BLENDER_EXECUTABLE)
  add_test(NAME blender_addon
           COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1 --python
                   ${PROJECT_SOURCE_DIR}/tests/blender/test_addon.py --
                   ${CMAKE_CURRENT_SOURCE_DIR} $<TARGET_FILE:smoothsketch_cli>
                   ${PROJECT_SOURCE_DIR}/tests/data/sketches)
  set_tests_properties(blender_addon PROPERTIES TIMEOUT 300)
  # The same through the Python package, in the environment python_package installs it in.
  if(NOT SMOOTHSKETCH_SANITIZE)
    add_test(NAME blender_addon_package
             COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1 --python
                     ${PROJECT_SOURCE_DIR}/tests/blender/test_addon.py --
                     ${CMAKE_CURRENT_SOURCE_DIR} $<TARGET_FILE:smoothsketch_cli>
                     ${PROJECT_SOURCE_DIR}/tests/data/sketches
                     ${PROJECT_BINARY_DIR}/tests/python/package/venv)
    set_tests_properties(blender_addon_package PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                         FIXTURES_REQUIRED python_venv)
  endif()
endif()
