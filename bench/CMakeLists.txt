# Timing programs. Each prints its figure with the machine it ran on.
add_executable(bench_explicit explicit_cost.cpp)
target_link_libraries(bench_explicit PRIVATE seatfe::seatfe OpenMP::OpenMP_CXX seatfe_warnings)
target_include_directories(bench_explicit PRIVATE ${PROJECT_SOURCE_DIR}/libseatfe/src)
add_executable(bench_peer_calculix peer_calculix.cpp)
target_link_libraries(bench_peer_calculix PRIVATE seatfe::seatfe seatfe_warnings)
add_executable(bench_contact contact_cost.cpp)
target_link_libraries(bench_contact PRIVATE seatfe::seatfe OpenMP::OpenMP_CXX seatfe_warnings)
