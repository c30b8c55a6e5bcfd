# Tests mirror the library's modules. Labels: unit, verification, validation, harness.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(seatfe_test_support INTERFACE)
target_include_directories(seatfe_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seatfe_test_support INTERFACE seatfe::seatfe GTest::gtest_main OpenMP::OpenMP_CXX seatfe_warnings)

# seatfe_test(NAME LABEL SOURCES...)
function(seatfe_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE seatfe_test_support)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libseatfe/src)
  target_compile_definitions(${name} PRIVATE
    SEATFE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SEATFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEATFE_CLI="$<TARGET_FILE:seatfe_cli>"
    SEATFE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  # one OpenMP thread per test process: ctest runs tests side by side (the determinism test
  # sets its own thread counts)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label}
    ENVIRONMENT "OMP_NUM_THREADS=1;LCM_DEFAULT_URL=memq://")
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

seatfe_test(test_material unit
  material/test_neo_hookean.cpp material/test_linear_elastic.cpp material/test_foam.cpp
  material/test_power_two_thirds.cpp)
seatfe_test(test_element unit element/test_solid_patch.cpp element/test_solid_tangent.cpp
  element/test_solid_batch.cpp element/test_foam_batch.cpp element/test_batch_chunk.cpp
  element/test_cavity_load.cpp element/test_membrane.cpp element/test_nodal_pressure.cpp)
seatfe_test(test_mesh unit mesh/test_curve.cpp mesh/test_box_mesh.cpp mesh/test_exterior_faces.cpp)
seatfe_test(test_measure unit measure/test_support_frame.cpp measure/test_support_forces.cpp
  measure/test_pressure_metrics.cpp measure/test_pressure_map.cpp measure/test_tissue_roi.cpp
  measure/test_frame_comparison.cpp measure/test_map_comparison.cpp)
seatfe_test(test_io unit io/test_png.cpp io/test_keyword_reader.cpp io/test_keyword_layouts.cpp io/test_deck_loader.cpp io/test_body_model_keywords.cpp io/test_unit_systems.cpp io/test_bad_decks.cpp io/test_writers.cpp
  io/test_frame_json.cpp io/test_xsensor.cpp io/test_toml_reader.cpp io/test_experiment_tables.cpp io/test_sweep_plan.cpp)
target_link_libraries(test_io PRIVATE ZLIB::ZLIB PNG::PNG)  # reads the compressed VTU and the PNGs back
seatfe_test(test_generate unit generate/test_seat.cpp generate/test_anthropometry.cpp
  generate/test_tet_mesher.cpp generate/test_body.cpp generate/test_body_shape.cpp
  generate/test_it_sliding.cpp)
seatfe_test(test_seat_problems verification generate/test_seat_problems.cpp)
seatfe_test(test_contact unit contact/test_search.cpp contact/test_penalty_law.cpp
  contact/test_contact_tangent.cpp contact/test_far_nodes.cpp contact/test_augment_undo.cpp)
seatfe_test(test_contact_problems verification contact/test_contact_problems.cpp)
seatfe_test(test_hertz verification contact/test_hertz.cpp)
seatfe_test(test_rigid unit rigid/test_rigid_body.cpp rigid/test_rigid_fit.cpp)
seatfe_test(test_rigid_explicit verification rigid/test_rigid_explicit.cpp rigid/test_joints.cpp)
seatfe_test(test_explicit verification solve/test_explicit.cpp solve/test_foam_dead_load.cpp
  solve/test_mass_scaling.cpp solve/test_run_profile.cpp)
seatfe_test(test_seating_validation validation study/test_seating_validation.cpp)
seatfe_test(test_study unit study/test_case_setup.cpp study/test_foot_support_rule.cpp
  study/test_sweep.cpp study/test_warm_start.cpp study/test_scenario.cpp)
seatfe_test(test_quasi_static verification solve/test_quasi_static.cpp solve/test_cavity.cpp
  solve/test_body_map_product.cpp solve/test_supernodal_substitution.cpp solve/test_blas_threads.cpp
  solve/test_float_supernodal_cholesky.cpp solve/test_smoothed_aggregation.cpp
  solve/test_cook_membrane.cpp)
if(SEATFE_BUILD_HARNESS)
  seatfe_test(test_cli harness harness/test_cli.cpp)
  add_dependencies(test_cli seatfe_cli)
  target_link_libraries(test_cli PRIVATE seatfe_lcmtypes)
  seatfe_test(test_hub harness harness/test_hub.cpp)
  add_dependencies(test_hub seatfe_cli)
  target_link_libraries(test_hub PRIVATE seatfe_lcmtypes)
  add_dependencies(test_hub seatfe_lcm_types)
  target_compile_definitions(test_hub PRIVATE
    SEATFE_DASHBOARD_PYTHON="${PROJECT_SOURCE_DIR}/.venv/bin/python3"
    SEATFE_LCM_PYTHON="${PROJECT_BINARY_DIR}/lcmtypes/python")
  # the dashboard runs in the .venv that scripts/setup.sh makes
  seatfe_test(test_dashboard harness harness/test_dashboard.cpp)
  target_link_libraries(test_dashboard PRIVATE seatfe_lcmtypes)
  add_dependencies(test_dashboard seatfe_lcm_types)
  target_compile_definitions(test_dashboard PRIVATE
    SEATFE_DASHBOARD_PYTHON="${PROJECT_SOURCE_DIR}/.venv/bin/python3"
    SEATFE_LCM_PYTHON="${PROJECT_BINARY_DIR}/lcmtypes/python")
  # the sweep distributed by mpirun over two ranks (skipped, with a message, without MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME sweep_under_mpirun
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/sweep_mpirun.sh ${MPIEXEC_EXECUTABLE}
        $<TARGET_FILE:seatfe_cli> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/tmp/sweep_mpi
        ${PROJECT_SOURCE_DIR}/.venv/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/sweep_plots.py)
    set_tests_properties(sweep_under_mpirun PROPERTIES LABELS harness TIMEOUT 300)
  else()
    message(STATUS "seatfe: no MPI: the test of the sweep under mpirun is skipped")
  endif()
  # compare and the dashboard against a hub that breaks off mid-message (a Python fake hub)
  add_test(NAME consumers_survive_a_hub_that_breaks_off
    COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python3
      ${CMAKE_CURRENT_SOURCE_DIR}/harness/consumers_survive_dropped_hub.py
      $<TARGET_FILE:seatfe_cli> ${PROJECT_SOURCE_DIR}/.venv/bin/python3
      ${PROJECT_SOURCE_DIR}/harness/dashboard/seatfe_dashboard.py
      ${CMAKE_CURRENT_BINARY_DIR}/tmp/dropped_hub)
  set_tests_properties(consumers_survive_a_hub_that_breaks_off PROPERTIES LABELS harness
    TIMEOUT 180 ENVIRONMENT "OMP_NUM_THREADS=1;LCM_DEFAULT_URL=memq://")
  seatfe_test(test_lcm_types harness harness/test_lcm_types.cpp harness/test_python_decode.cpp
    harness/test_message_check.cpp ${PROJECT_SOURCE_DIR}/harness/message_check.cpp
    harness/test_channel_pattern.cpp ${PROJECT_SOURCE_DIR}/harness/channel_pattern.cpp)
  target_link_libraries(test_lcm_types PRIVATE seatfe_lcmtypes)
  target_include_directories(test_lcm_types PRIVATE ${PROJECT_SOURCE_DIR}/harness)
  # the Python types generated beside the C++ ones, decoded by the system python3
  find_program(SEATFE_PYTHON3 python3 REQUIRED)
  add_dependencies(test_lcm_types seatfe_lcm_types)
  target_compile_definitions(test_lcm_types PRIVATE SEATFE_PYTHON="${SEATFE_PYTHON3}"
    SEATFE_LCM_PYTHON="${PROJECT_BINARY_DIR}/lcmtypes/python")
endif()

# lcm-spy's type database decodes every message of a log seatfe wrote, with the jar the build
# makes (lcmtypes/README.md); where the build has no JDK there is no jar and no test
if(SEATFE_BUILD_HARNESS AND SEATFE_LCM_JAVA_JAR)
  set(spy_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  add_custom_command(OUTPUT ${spy_dir}/DecodeLog.class
    COMMAND ${CMAKE_COMMAND} -E make_directory ${spy_dir}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${SEATFE_LCM_JAR} -d ${spy_dir}
      ${CMAKE_CURRENT_SOURCE_DIR}/harness/java/DecodeLog.java
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/java/DecodeLog.java
    COMMENT "javac: the lcm-spy decoding check")
  add_custom_target(seatfe_spy_check ALL DEPENDS ${spy_dir}/DecodeLog.class seatfe_lcm_java)
  set(spy_log ${CMAKE_CURRENT_BINARY_DIR}/tmp/spy.lcmlog)
  add_test(NAME lcm_spy_decodes_a_seatfe_log COMMAND sh -c
    "rm -f '${spy_log}' && '$<TARGET_FILE:seatfe_cli>' solve '${PROJECT_SOURCE_DIR}/data/examples/sphere_on_foam.k' --quiet --no-vtu --out '${CMAKE_CURRENT_BINARY_DIR}/tmp/spy_out' --lcm-log '${spy_log}' && '${Java_JAVA_EXECUTABLE}' -Djava.awt.headless=true -cp '${SEATFE_LCM_JAR}:${SEATFE_LCM_JAVA_JAR}:${spy_dir}' DecodeLog '${spy_log}'")
  # DecodeLog exits 1 unless the log has events and every one decoded
  set_tests_properties(lcm_spy_decodes_a_seatfe_log PROPERTIES LABELS harness TIMEOUT 120)
endif()

# The C API (docs/c-api.md): two programs written in C (compiled as C99, not C++) and the
# comparison of what the first read back with the same decks solved through the C++ API.
find_package(Threads REQUIRED)
foreach(prog c_api_drive c_api_misuse)
  add_executable(${prog} capi/${prog}.c)
  set_target_properties(${prog} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_link_libraries(${prog} PRIVATE seatfe::seatfe_c Threads::Threads m seatfe_warnings)
endforeach()
set(SEATFE_CAPI_OUT ${CMAKE_CURRENT_BINARY_DIR}/tmp/c_api_results.txt)
add_test(NAME c_api_drive
  COMMAND c_api_drive ${PROJECT_SOURCE_DIR}/data ${SEATFE_CAPI_OUT} ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set_tests_properties(c_api_drive PROPERTIES LABELS verification FIXTURES_SETUP capi_results
  ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME c_api_misuse
  COMMAND c_api_misuse ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set_tests_properties(c_api_misuse PROPERTIES LABELS unit ENVIRONMENT "OMP_NUM_THREADS=1")
find_program(SEATFE_NM nm REQUIRED)
add_test(NAME c_api_exports COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:seatfe_c>
  -DHEADER=${PROJECT_SOURCE_DIR}/libseatfe/include/seatfe/seatfe.h -DNM=${SEATFE_NM}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/capi/check_exports.cmake)
set_tests_properties(c_api_exports PROPERTIES LABELS unit)
add_executable(test_c_api capi/test_c_api.cpp)
target_link_libraries(test_c_api PRIVATE seatfe_test_support seatfe::seatfe_c)
target_compile_definitions(test_c_api PRIVATE SEATFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEATFE_CAPI_OUT="${SEATFE_CAPI_OUT}")
gtest_discover_tests(test_c_api DISCOVERY_TIMEOUT 60 PROPERTIES LABELS verification
  FIXTURES_REQUIRED capi_results ENVIRONMENT "OMP_NUM_THREADS=1")
find_program(SEATFE_PYTHON3_FOR_EXAMPLES python3)
if(SEATFE_PYTHON3_FOR_EXAMPLES)
# The Python ctypes example runs a deck through libseatfe_c and checks its own forces.
add_test(NAME python_ctypes_example
  COMMAND ${SEATFE_PYTHON3_FOR_EXAMPLES} ${PROJECT_SOURCE_DIR}/examples/python/ctypes_forces.py
    --lib $<TARGET_FILE:seatfe_c> ${PROJECT_SOURCE_DIR}/data/examples/sphere_on_foam.k)
set_tests_properties(python_ctypes_example PROPERTIES LABELS harness
  ENVIRONMENT "OMP_NUM_THREADS=1")
endif()

# The validation report's generator (scripts/validation_report.py) on synthetic frames; it
# needs numpy and matplotlib from the project's .venv (scripts/setup.sh installs them).
if(EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python3)
  add_test(NAME validation_report_on_synthetic_frames
    COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python3
      ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_validation_report.py ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/tmp/validation_report)
  set_tests_properties(validation_report_on_synthetic_frames PROPERTIES LABELS unit TIMEOUT 120)
else()
  message(STATUS "seatfe: no .venv/bin/python3: the validation report's test is skipped")
endif()

# An outside CMake project finds the installed library with find_package(seatfe).
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSEATFE_BUILD=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS unit TIMEOUT 300)
