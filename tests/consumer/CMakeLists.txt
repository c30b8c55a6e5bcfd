# A tiny outside project: proves that an installed seatfe is found with find_package.
cmake_minimum_required(VERSION 3.25)
project(seatfe_consumer LANGUAGES CXX)
find_package(seatfe REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seatfe::seatfe)
