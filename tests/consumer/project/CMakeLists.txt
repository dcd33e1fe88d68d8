# SPDX-License-Identifier: GPL-3.0-or-later
# A library user's project: the README's example, built against the installed package.
cmake_minimum_required(VERSION 3.20)
project(smoothsketch_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(smoothsketch 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE smoothsketch::smoothsketch)
