# SPDX-License-Identifier: GPL-3.0-or-later
# docs_match_code: every limit, default, range and tuned constant README.md and docs/ state is
# the code's (check_docs.py says how it reads them).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_match_code
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:smoothsketch_cli>)
