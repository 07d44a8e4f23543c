add_subdirectory(io)
add_subdirectory(quality)
add_subdirectory(cmap)
add_subdirectory(singularity)
add_subdirectory(base_complex)
add_subdirectory(sheets)
add_subdirectory(collapse)
add_subdirectory(geometry)
add_subdirectory(align)
add_subdirectory(reparam)
add_subdirectory(report)
add_subdirectory(generate)
add_subdirectory(view)

# The umbrella target users link.
add_library(hexcmap INTERFACE)
add_library(hexcmap::hexcmap ALIAS hexcmap)
target_link_libraries(hexcmap INTERFACE hexcmap_io hexcmap_quality hexcmap_cmap
                                        hexcmap_singularity hexcmap_base_complex hexcmap_sheets hexcmap_collapse hexcmap_geometry hexcmap_align hexcmap_reparam hexcmap_report hexcmap_generate hexcmap_view)
