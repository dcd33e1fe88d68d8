# SPDX-License-Identifier: GPL-3.0-or-later
# Web tests (node): the JSON API against the real server, and the browser end-to-end test with
# Debian's Chromium driven by playwright-core (installed by the web app's npm ci).
find_program(NODE_PROGRAM node)
if(NOT NODE_PROGRAM OR NOT TARGET smoothsketch_web)
  message(STATUS "smoothsketch: web tests not registered (needs node, npm and the web app)")
  return()
endif()
set(web_env
  "SMOOTHSKETCH_CLI=$<TARGET_FILE:smoothsketch_cli>"
  "SMOOTHSKETCH_WEB_ROOT=${SMOOTHSKETCH_WEB_OUT}"
  "SMOOTHSKETCH_E2E_OUT=${CMAKE_BINARY_DIR}/e2e")
add_test(NAME web_api COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/api.test.mjs)
set_tests_properties(web_api PROPERTIES ENVIRONMENT "${web_env}" TIMEOUT 180)
add_test(NAME web_e2e COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.test.mjs)
# Alone: a headless browser with software WebGL wants both cores.
set_tests_properties(web_e2e PROPERTIES ENVIRONMENT "${web_env}" TIMEOUT 600 RUN_SERIAL TRUE)
