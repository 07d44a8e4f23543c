# correction: candidate correction by a zig-zag quad surface (§4.4), B' as a
# partition of the input's hexes.  Plain arrays; Boost.Graph for Yen's paths.
add_library(hexcmap_correction correction.cpp remove.cpp)
target_include_directories(hexcmap_correction PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_correction PUBLIC hexcmap_core hexcmap_reparam hexcmap_report PRIVATE hexcmap_geometry hexcmap_quality Boost::boost hexcmap_warnings)
