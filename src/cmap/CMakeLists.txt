# cmap: the Hex_map type, its builder, local frame and validity.
add_library(hexcmap_cmap
  face_matching.cpp   # no CGAL
  hex_map.cpp
  build.cpp
  validity.cpp
  split_nonmanifold.cpp  # no CGAL
  huge_page_allocator.cpp)  # no CGAL
target_include_directories(hexcmap_cmap PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_cmap PUBLIC CGAL::CGAL hexcmap_core PRIVATE Threads::Threads hexcmap_warnings)
