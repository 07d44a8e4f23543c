# optimize: the structure-aware optimization of §5.3 (edge and face domains),
# on plain arrays; oneTBB runs the domains of one colour in parallel.
add_library(hexcmap_optimize domains.cpp)
target_include_directories(hexcmap_optimize PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_optimize PUBLIC hexcmap_core hexcmap_quality hexcmap_volume_map
                      PRIVATE TBB::tbb hexcmap_warnings)
