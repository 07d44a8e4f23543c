# io: file formats <-> Hex_mesh arrays.  No CGAL here.
add_library(hexcmap_io
  atomic_file.cpp
  finish_mesh.cpp
  input_error.cpp
  output_path.cpp
  medit.cpp
  read_mesh.cpp
  text_format.cpp
  text_scanner.cpp
  vtk.cpp)
# Relative to this file, so that fuzz/ can build the module on its own.
target_include_directories(hexcmap_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
target_link_libraries(hexcmap_io PUBLIC hexcmap_core PRIVATE hexcmap_warnings)
