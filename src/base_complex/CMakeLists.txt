# base_complex: separation surfaces, the partition, the block map B (§3.2).
add_library(hexcmap_base_complex base_complex.cpp)
target_include_directories(hexcmap_base_complex PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_base_complex PUBLIC hexcmap_singularity hexcmap_cmap PRIVATE hexcmap_warnings)
