# singularity: edge valences, singular curves and nodes as a Boost.Graph (§3.1).
add_library(hexcmap_singularity singularity.cpp)
target_include_directories(hexcmap_singularity PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hexcmap_singularity PUBLIC hexcmap_cmap Boost::boost PRIVATE hexcmap_warnings)
