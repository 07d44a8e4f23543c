# reparam: component-wise re-parameterization and discretization from a
# block structure (§5.1-5.2), and `remesh`.  Plain arrays; Eigen inside.
add_library(hexcmap_reparam block_structure.cpp mean_value.cpp volume_map.cpp reparameterize.cpp remesh.cpp)
target_include_directories(hexcmap_reparam PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_reparam PUBLIC hexcmap_io hexcmap_quality hexcmap_report
                      PRIVATE hexcmap_geometry Eigen3::Eigen hexcmap_warnings)
