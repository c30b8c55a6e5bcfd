# libseatfe: the C++ library. Public headers under include/seatfe/, one folder per module.
configure_file(src/core/seatfe_version_config.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/seatfe_version_config.hpp @ONLY)

# CGAL (Mesh_3) in its one translation unit, compiled apart: CGAL's -frounding-math (its interval
# arithmetic needs it) stays there; elsewhere it would make every sqrt a call that blocks the
# element lanes' vectorisation (foam_batch.hpp)
add_library(seatfe_cgal OBJECT src/generate/tet_mesher.cpp)
set_target_properties(seatfe_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(seatfe_cgal PRIVATE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> src)
target_link_libraries(seatfe_cgal PRIVATE Eigen3::Eigen CGAL::CGAL seatfe_warnings)
target_compile_features(seatfe_cgal PRIVATE cxx_std_20)

add_library(seatfe $<TARGET_OBJECTS:seatfe_cgal>
  src/core/version.cpp
  src/mesh/curve.cpp
  src/mesh/model.cpp
  src/mesh/box_mesh.cpp
  src/mesh/exterior_faces.cpp
  src/material/neo_hookean_law.cpp
  src/material/linear_elastic_law.cpp
  src/material/foam_law.cpp
  src/material/law.cpp
  src/element/solid_block.cpp
  src/element/nodal_pressure.cpp
  src/element/hex8_shape.cpp
  src/element/batch_chunk.cpp
  src/element/colouring.cpp
  src/element/cavity_load.cpp
  src/element/membrane.cpp
  src/element/pressure_load.cpp
  src/measure/support_frame.cpp
  src/measure/support_forces.cpp
  src/measure/pressure_map.cpp
  src/measure/pressure_metrics.cpp
  src/measure/tissue_roi.cpp
  src/measure/frame.cpp
  src/measure/frame_comparison.cpp
  src/measure/map_comparison.cpp
  src/generate/seat.cpp
  src/generate/anthropometry.cpp
  src/generate/body_shape.cpp
  src/generate/body.cpp
  src/generate/it_sliding.cpp
  src/study/scenario.cpp
  src/study/seat_frame.cpp
  src/study/seating.cpp
  src/study/case_setup.cpp
  src/study/seating_run.cpp
  src/study/foot_support_rule.cpp
  src/study/sweep.cpp
  src/study/sweep_people.cpp
  src/study/warm_start.cpp
  src/rigid/rigid_body.cpp
  src/rigid/joint.cpp
  src/rigid/rigid_fit.cpp
  src/contact/surface.cpp
  src/contact/segment_geometry.cpp
  src/contact/brute_force_search.cpp
  src/contact/embree_search.cpp
  src/contact/contact_system.cpp
  src/solve/discretisation.cpp
  src/solve/explicit_solver.cpp
  src/solve/log.cpp
  src/solve/tangent_assembly.cpp
  src/solve/body_map_product.cpp
  src/solve/supernodal_substitution.cpp
  src/solve/float_supernodal_cholesky.cpp
  src/solve/smoothed_aggregation.cpp
  src/solve/blas_threads.cpp
  src/solve/quasi_static_solver.cpp
  src/solve/load_stepper.cpp
  src/io/card_reader.cpp
  src/io/deck_loader.cpp
  src/io/parameter_expression.cpp
  src/io/set_definitions.cpp
  src/io/keyword_reader.cpp
  src/io/keywords/deck.cpp
  src/io/keywords/controls.cpp
  src/io/keywords/curves.cpp
  src/io/keywords/materials.cpp
  src/io/keywords/parts_sections.cpp
  src/io/keywords/nodes_elements.cpp
  src/io/keywords/sets.cpp
  src/io/keywords/boundaries_loads.cpp
  src/io/keywords/contacts_walls.cpp
  src/io/keywords/constraints.cpp
  src/io/keywords/registry.cpp
  src/io/keyword_catalogue.cpp
  src/io/unit_systems.cpp
  src/io/keyword_writer.cpp
  src/io/vtu_writer.cpp
  src/io/json_writer.cpp
  src/io/json_reader.cpp
  src/io/frame_json.cpp
  src/io/foam_curve_file.cpp
  src/io/xsensor_reader.cpp
  src/io/toml_reader.cpp
  src/io/sweep_plan.cpp
  src/io/experiment_tables.cpp
  src/io/png_writer.cpp
)
add_library(seatfe::seatfe ALIAS seatfe)
target_include_directories(seatfe
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated src)
target_link_libraries(seatfe PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX
  embree $<LINK_ONLY:CGAL::CGAL> SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunlinsolspfgmr ${CHOLMOD_LIBRARY} LAPACK::LAPACK ZLIB::ZLIB PNG::PNG ${CMAKE_DL_LIBS}
  $<BUILD_INTERFACE:seatfe_warnings>)
target_include_directories(seatfe PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_include_directories(seatfe SYSTEM PRIVATE ${TOMLPP_INCLUDE_DIR} ${NLOHMANN_JSON_INCLUDE_DIR})
# sqrt without the errno check (the library never reads errno; a negative argument still gives
# NaN): lets the element lanes' square roots vectorise (foam_batch.hpp)
target_compile_options(seatfe PRIVATE -fno-math-errno)
# calls inside the library go straight to their function, not through the PLT (no symbol of it
# is meant to be interposed)
target_compile_options(seatfe PRIVATE -fno-semantic-interposition)
target_compile_features(seatfe PUBLIC cxx_std_20)
set_target_properties(seatfe PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON EXPORT_NAME seatfe)

# The C API (include/seatfe/seatfe.h, docs/c-api.md): its own library, exporting only the
# seatfe_* functions; everything C++ stays inside libseatfe.
add_library(seatfe_c src/capi/registry.cpp src/capi/model_api.cpp src/capi/results_api.cpp)
add_library(seatfe::seatfe_c ALIAS seatfe_c)
target_include_directories(seatfe_c
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seatfe_c PRIVATE seatfe $<BUILD_INTERFACE:seatfe_warnings>)
target_compile_definitions(seatfe_c PRIVATE SEATFE_C_BUILDING
  SEATFE_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/seatfe")
set_target_properties(seatfe_c PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON EXPORT_NAME seatfe_c INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/capi/seatfe_c.map)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(seatfe_c PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/capi/seatfe_c.map")
endif()

install(TARGETS seatfe seatfe_c EXPORT seatfeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/seatfe DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
