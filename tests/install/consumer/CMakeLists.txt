# A project outside fxrt using its installed package, as the README shows.
cmake_minimum_required(VERSION 3.25)
project(fxrt_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fxrt REQUIRED)

add_executable(fxrt_consumer main.cpp)
target_link_libraries(fxrt_consumer PRIVATE fxrt::fxrt)
