# A tiny consumer of an installed zmpkit, built in CI: proves find_package(zmpkit) and the
# zmpkit::core target's usage requirements work from outside the source tree.
cmake_minimum_required(VERSION 3.25)
project(zmpkit_consumer LANGUAGES CXX)

find_package(zmpkit 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE zmpkit::core)
