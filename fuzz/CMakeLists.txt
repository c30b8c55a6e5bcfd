# libFuzzer targets for every reader of outside input (docs/user-guide.md, "Fuzzing"): built by
# the top-level option SEATFE_FUZZ with clang, alone (no solver, no LCM): each target compiles
# the readers it calls with AddressSanitizer and UndefinedBehaviorSanitizer. The LCM messages'
# target needs lcm-gen (liblcm-bin) for the message types.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SEATFE_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DSEATFE_FUZZ=ON ...")
endif()
set(src ${PROJECT_SOURCE_DIR}/libseatfe/src)
add_library(seatfe_readers STATIC
  ${src}/io/card_reader.cpp
  ${src}/io/deck_loader.cpp
  ${src}/io/parameter_expression.cpp
  ${src}/io/set_definitions.cpp
  ${src}/io/unit_systems.cpp
  ${src}/io/keyword_reader.cpp
  ${src}/io/keywords/deck.cpp
  ${src}/io/keywords/controls.cpp
  ${src}/io/keywords/curves.cpp
  ${src}/io/keywords/materials.cpp
  ${src}/io/keywords/parts_sections.cpp
  ${src}/io/keywords/nodes_elements.cpp
  ${src}/io/keywords/sets.cpp
  ${src}/io/keywords/boundaries_loads.cpp
  ${src}/io/keywords/contacts_walls.cpp
  ${src}/io/keywords/constraints.cpp
  ${src}/io/keywords/registry.cpp
  ${src}/io/keyword_catalogue.cpp
  ${src}/io/toml_reader.cpp
  ${src}/io/sweep_plan.cpp
  ${src}/study/sweep_people.cpp
  ${src}/generate/anthropometry.cpp
  ${src}/io/json_reader.cpp
  ${src}/io/json_writer.cpp
  ${src}/io/frame_json.cpp
  ${src}/measure/frame.cpp
  ${src}/measure/support_forces.cpp
  ${src}/measure/support_frame.cpp
  ${src}/io/xsensor_reader.cpp
  ${src}/mesh/model.cpp
  ${src}/mesh/curve.cpp
  ${src}/element/hex8_shape.cpp
  ${src}/material/foam_law.cpp
  ${src}/material/linear_elastic_law.cpp
  ${src}/material/neo_hookean_law.cpp
  ${src}/material/law.cpp)
target_include_directories(seatfe_readers PUBLIC ${PROJECT_SOURCE_DIR}/libseatfe/include ${src})
target_include_directories(seatfe_readers SYSTEM PRIVATE ${TOMLPP_INCLUDE_DIR} ${NLOHMANN_JSON_INCLUDE_DIR})
target_link_libraries(seatfe_readers PUBLIC Eigen3::Eigen)
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)
target_compile_options(seatfe_readers PRIVATE ${fuzz_flags})
# the LCM messages' checked decoding, on the types lcm-gen makes from lcmtypes/
add_subdirectory(${PROJECT_SOURCE_DIR}/lcmtypes ${PROJECT_BINARY_DIR}/lcmtypes)
add_executable(fuzz_lcm_messages fuzz_lcm_messages.cpp ${PROJECT_SOURCE_DIR}/harness/message_check.cpp)
target_include_directories(fuzz_lcm_messages PRIVATE ${PROJECT_SOURCE_DIR}/harness)
target_compile_options(fuzz_lcm_messages PRIVATE ${fuzz_flags})
target_link_libraries(fuzz_lcm_messages PRIVATE seatfe_lcmtypes)
target_link_options(fuzz_lcm_messages PRIVATE -fsanitize=fuzzer,address,undefined)
foreach(t keyword_deck scenario_toml xsensor json)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE ${fuzz_flags})
  target_link_libraries(fuzz_${t} PRIVATE seatfe_readers)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
