# test_io: the io module's GoogleTest suite.  Set HEXCMAP_DATASETS to the
# folder holding "2012 - All-Hex Meshing using Singularity-Restricted Field"
# to include the published meshes (skipped otherwise).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
add_executable(test_io
  atomic_file_test.cpp
  datasets_test.cpp
  guarantees_test.cpp
  medit_test.cpp
  read_mesh_test.cpp
  vtk_test.cpp
  write_test.cpp)
target_link_libraries(test_io PRIVATE hexcmap_io GTest::gtest_main hexcmap_warnings)
include(GoogleTest)
gtest_discover_tests(test_io)
