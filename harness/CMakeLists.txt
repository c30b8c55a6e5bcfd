# Command-line tools on top of libseatfe; LCM (the live publisher) is linked here only.
add_executable(seatfe_cli
  options.cpp
  main.cpp
  data_dir.cpp
  message_check.cpp
  solve_command.cpp
  terminal_progress.cpp
  summary.cpp
  lcm_publisher.cpp
  frame_messages.cpp
  replay_command.cpp
  compare_command.cpp
  seat_command.cpp
  run_command.cpp
  run_outputs.cpp
  sweep_command.cpp
  sweep_mpi.cpp
  tcpq_hub.cpp
  channel_pattern.cpp
  hub_command.cpp)
# the installed command finds libseatfe in PREFIX/lib
set_target_properties(seatfe_cli PROPERTIES OUTPUT_NAME seatfe
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(seatfe_cli PRIVATE seatfe::seatfe seatfe_lcmtypes OpenMP::OpenMP_CXX
  seatfe_warnings)
target_include_directories(seatfe_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS seatfe_cli EXPORT seatfeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# MPI (OpenMPI from Debian) for `seatfe sweep` under mpirun; without it the sweep runs serially
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(seatfe_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(seatfe_cli PRIVATE SEATFE_HAVE_MPI=1)
else()
  message(STATUS "seatfe: no MPI found: seatfe sweep runs its cases in one process")
endif()

