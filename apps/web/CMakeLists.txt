# SPDX-License-Identifier: GPL-3.0-or-later
# The browser app: `npm ci` then esbuild bundles src/ with three.js (from the npm registry, no
# CDN) into SMOOTHSKETCH_WEB_OUT, next to the CLI, where `smoothsketch serve` finds it. The C++
# build does not depend on it: without npm the server still answers the API.
find_program(NODE_PROGRAM node)
find_program(NPM_PROGRAM npm)
if(NOT SMOOTHSKETCH_WEB OR NOT NODE_PROGRAM OR NOT NPM_PROGRAM)
  message(STATUS "smoothsketch: web app not built (SMOOTHSKETCH_WEB=${SMOOTHSKETCH_WEB}, node=${NODE_PROGRAM}, npm=${NPM_PROGRAM})")
  return()
endif()

set(stamp ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)
add_custom_command(OUTPUT ${stamp}
  COMMAND ${NPM_PROGRAM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci (apps/web: three, esbuild, playwright-core)"
  VERBATIM)
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
file(GLOB web_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
add_custom_command(OUTPUT ${SMOOTHSKETCH_WEB_OUT}/index.html ${SMOOTHSKETCH_WEB_OUT}/app.js
  COMMAND ${NODE_PROGRAM} build.mjs --outdir ${SMOOTHSKETCH_WEB_OUT} --examples ${PROJECT_SOURCE_DIR}/examples
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${stamp} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${web_sources} ${web_examples}
  COMMENT "Bundling the web app into ${SMOOTHSKETCH_WEB_OUT}"
  VERBATIM)
add_custom_target(smoothsketch_web ALL DEPENDS ${SMOOTHSKETCH_WEB_OUT}/index.html)
install(DIRECTORY ${SMOOTHSKETCH_WEB_OUT}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/smoothsketch/web OPTIONAL)
