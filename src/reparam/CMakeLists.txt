# reparam: component-wise re-parameterization and discretization from a
# block structure (§5.1-5.2), and `remesh`.  Plain arrays; Eigen inside.
# hexcmap_volume_map is the map of hex regions to parameter space that the
# re-parameterization and the structure optimization (src/optimize) share.
add_library(hexcmap_volume_map mean_value.cpp volume_map.cpp)
target_include_directories(hexcmap_volume_map PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_volume_map PUBLIC hexcmap_core PRIVATE Eigen3::Eigen hexcmap_warnings)

add_library(hexcmap_reparam block_structure.cpp reparameterize.cpp block_frames.cpp b_edges_faces.cpp
            parameterization.cpp sizing.cpp sampling.cpp remesh.cpp)
target_include_directories(hexcmap_reparam PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_reparam PUBLIC hexcmap_core hexcmap_quality hexcmap_report hexcmap_volume_map
                      PRIVATE hexcmap_geometry hexcmap_optimize Eigen3::Eigen hexcmap_warnings)
