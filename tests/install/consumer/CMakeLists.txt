# A project outside the tree that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(stringnet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(stringnet 0.1 REQUIRED CONFIG)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE stringnet::sandbox)
