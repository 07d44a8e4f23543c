# generate: meshes of known structure (grids, singular columns, pillowed
# sheets), random transforms / relabelings and shaken vertices.  No CGAL.
add_library(hexcmap_generate generators.cpp)
target_include_directories(hexcmap_generate PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_generate PUBLIC hexcmap_core PRIVATE hexcmap_quality hexcmap_warnings)
