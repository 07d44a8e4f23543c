# align: the alignment job end to end (removals, geometry, checks, report).
add_library(hexcmap_align align.cpp align_collapse.cpp align_correction.cpp)
target_include_directories(hexcmap_align PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_align PUBLIC hexcmap_core hexcmap_quality hexcmap_reparam hexcmap_correction PRIVATE hexcmap_collapse hexcmap_order hexcmap_geometry hexcmap_warnings)
