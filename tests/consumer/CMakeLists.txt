# A tiny outside project: proves that an installed seatfe is found with find_package.
cmake_minimum_required(VERSION 3.25)
project(seatfe_consumer LANGUAGES CXX C)
find_package(seatfe REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seatfe::seatfe)
# and a C program through the C API
add_executable(consumer_c consumer_c.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(consumer_c PRIVATE seatfe::seatfe_c m)
