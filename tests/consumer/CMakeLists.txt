# A separate project that uses an installed frenetix the way a library user would: find_package,
# link frenetix::frenetix, plan the embedded scenario through the library API.
cmake_minimum_required(VERSION 3.25)
project(frenetix_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(frenetix 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE frenetix::frenetix)
