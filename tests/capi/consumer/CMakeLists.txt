# An engine's build, outside the LODkit tree: finds the installed package and links it both ways.
cmake_minimum_required(VERSION 3.16)
project(lodkit_consumer LANGUAGES C)

find_package(lodkit 0.1 CONFIG REQUIRED)

add_executable(consumer_shared main.c)
target_link_libraries(consumer_shared PRIVATE lodkit::lodkit)

add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE lodkit::lodkit_static)
