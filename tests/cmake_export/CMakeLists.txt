# A consumer of the installed library: proves the exported rhap::rhap target works.
cmake_minimum_required(VERSION 3.22)
project(rhap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rhap REQUIRED)
add_executable(rhap_consumer main.cc)
target_link_libraries(rhap_consumer PRIVATE rhap::rhap)
