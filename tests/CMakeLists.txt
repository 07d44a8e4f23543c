find_package(GTest REQUIRED)
find_package(rapidcheck CONFIG REQUIRED)
include(GoogleTest)

# Datasets (copyrighted, never committed): tests that need them read the
# folder from HEXCMAP_DATASETS at run time and skip when it is unset.

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/write_test.cpp)
  add_subdirectory(io)
endif()

# Unit tests of the map modules: one program (CGAL compiles once per TU).
add_executable(test_cmap
  cmap/test_build.cpp
  cmap/test_validity.cpp
  cmap/test_build_glued.cpp
  cmap/test_split_nonmanifold.cpp
  cmap/test_orientation_errors.cpp
  singularity/test_singularity.cpp
  quality/test_scaled_jacobian.cpp
  generate/test_generators.cpp
  base_complex/test_base_complex.cpp
  base_complex/test_base_complex_twisted.cpp
  sheets/test_sheets.cpp
  collapse/test_collapse.cpp
  collapse/test_refine.cpp
  geometry/test_boundary_surface.cpp
  geometry/test_features.cpp
  geometry/test_shape.cpp
  geometry/test_smooth.cpp
  geometry/test_untangle.cpp)
target_include_directories(test_cmap PRIVATE support)
target_link_libraries(test_cmap PRIVATE hexcmap::hexcmap TBB::tbb GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_cmap DISCOVERY_TIMEOUT 60)

# The Coq model of sheet collapse run against the code (proofs/).
add_subdirectory(proofs)

# RapidCheck properties on generated meshes.
add_executable(test_properties properties/test_hex_map_properties.cpp
  properties/test_base_complex_properties.cpp
  properties/test_collapse_properties.cpp
  properties/test_align_properties.cpp
  properties/test_geometry_properties.cpp)
target_include_directories(test_properties PRIVATE support)
target_link_libraries(test_properties PRIVATE hexcmap::hexcmap rapidcheck rapidcheck_gtest
                      GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_properties DISCOVERY_TIMEOUT 60)

# The re-parameterization: mean value weights and block sampling (Eigen).
add_executable(test_reparam reparam/test_mean_value.cpp reparam/test_reparameterize.cpp reparam/test_block_partition.cpp)
target_link_libraries(test_reparam PRIVATE hexcmap::hexcmap Eigen3::Eigen rapidcheck rapidcheck_gtest
                      GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_reparam DISCOVERY_TIMEOUT 60)

# The structure optimization of §5.3 (edge and face domains).
add_executable(test_optimize optimize/test_domains.cpp)
target_link_libraries(test_optimize PRIVATE hexcmap::hexcmap rapidcheck rapidcheck_gtest GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_optimize DISCOVERY_TIMEOUT 60)

# The published meshes (skipped unless HEXCMAP_DATASETS is set).
add_executable(test_datasets datasets/test_li2012.cpp datasets/test_li2012_remesh.cpp datasets/test_li2012_correction.cpp datasets/test_hexalab_archive.cpp)
target_include_directories(test_datasets PRIVATE support)
target_link_libraries(test_datasets PRIVATE hexcmap::hexcmap GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_datasets DISCOVERY_TIMEOUT 60)

# End-to-end tests of the command-line tool.
add_executable(test_cli cli/test_cli.cpp cli/test_cli_guarantees.cpp cli/test_cli_remesh.cpp cli/test_cli_correction.cpp
               cli/test_cli_table.cpp)
target_link_libraries(test_cli PRIVATE hexcmap_io hexcmap_generate nlohmann_json::nlohmann_json
                      GTest::gtest_main hexcmap_warnings)
target_compile_definitions(test_cli PRIVATE HEXCMAP_EXE="$<TARGET_FILE:hexcmap_cli>")
add_dependencies(test_cli hexcmap_cli)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

# End-to-end tests on multi-block meshes gmsh generates from tests/gmsh/*.geo
# at run time (skipped when gmsh is not on PATH).
add_executable(test_gmsh gmsh/test_gmsh_meshes.cpp)
target_link_libraries(test_gmsh PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main hexcmap_warnings)
target_compile_definitions(test_gmsh PRIVATE HEXCMAP_EXE="$<TARGET_FILE:hexcmap_cli>"
                           HEXCMAP_GMSH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gmsh")
add_dependencies(test_gmsh hexcmap_cli)
gtest_discover_tests(test_gmsh DISCOVERY_TIMEOUT 60)

# `hexcmap view`: the command end to end (bad input, what the page holds),
# and the page in headless Chromium (tests/view/test_view_page.py: screenshots
# and DOM checked; pages broken on purpose must fail those checks; skipped,
# exit 77, when chromium is not on PATH).
add_executable(test_view_cli view/test_view_cli.cpp)
target_include_directories(test_view_cli PRIVATE cli)
target_link_libraries(test_view_cli PRIVATE hexcmap_io hexcmap_generate nlohmann_json::nlohmann_json
                      GTest::gtest_main hexcmap_warnings)
target_compile_definitions(test_view_cli PRIVATE HEXCMAP_EXE="$<TARGET_FILE:hexcmap_cli>")
add_dependencies(test_view_cli hexcmap_cli)
gtest_discover_tests(test_view_cli DISCOVERY_TIMEOUT 60)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ViewPage.InChromium
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_page.py $<TARGET_FILE:hexcmap_cli>)
  add_test(NAME ViewPage.BrokenPagesFailTheChecks
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_page.py $<TARGET_FILE:hexcmap_cli> --faults)
  set_tests_properties(ViewPage.InChromium ViewPage.BrokenPagesFailTheChecks PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  message(WARNING "python3 not found: the ViewPage browser tests are not added")
endif()

# Yen's k shortest loopless paths (graph/yen_ksp.h, header-only, on
# Boost.Graph) against brute-force enumeration of simple paths.
add_executable(test_graph graph/test_yen_ksp.cpp)
target_include_directories(test_graph PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(test_graph PRIVATE Boost::boost rapidcheck rapidcheck_gtest GTest::gtest_main hexcmap_warnings)
gtest_discover_tests(test_graph DISCOVERY_TIMEOUT 60)

# The candidate correction (§4.4) on generated meshes.
add_executable(test_correction correction/test_correction.cpp)
target_link_libraries(test_correction PRIVATE hexcmap_correction hexcmap_report hexcmap_generate hexcmap_io hexcmap_geometry hexcmap_quality rapidcheck rapidcheck_gtest GTest::gtest_main hexcmap_warnings)
target_include_directories(test_correction PRIVATE support)
gtest_discover_tests(test_correction DISCOVERY_TIMEOUT 60)
