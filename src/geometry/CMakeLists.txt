# geometry: the boundary surface and its features (closest points, Hausdorff
# distance), untangling and smoothing.
# Plain arrays in; CGAL's AABB tree inside this TU only; the untangler's
# energy and closest points and the smoothing's sweeps on oneTBB.
add_library(hexcmap_geometry boundary_surface.cpp features.cpp hex_rings.cpp shape.cpp smooth.cpp untangle.cpp)
target_include_directories(hexcmap_geometry PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_geometry PUBLIC hexcmap_core hexcmap_quality PRIVATE CGAL::CGAL hexcmap_cmap Threads::Threads TBB::tbb hexcmap_warnings)
