# quality: per-hex measures on plain arrays.  No CGAL.
add_library(hexcmap_quality scaled_jacobian.cpp)
target_include_directories(hexcmap_quality PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_quality PUBLIC hexcmap_core PRIVATE hexcmap_warnings)
