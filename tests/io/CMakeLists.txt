add_executable(test_io
  atomic_file_test.cpp
  datasets_test.cpp
  medit_test.cpp
  read_mesh_test.cpp
  vtk_test.cpp
  write_test.cpp)
target_link_libraries(test_io PRIVATE hexcmap_io GTest::gtest_main hexcmap_warnings)
include(GoogleTest)
gtest_discover_tests(test_io)
