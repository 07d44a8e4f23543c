# core: the plain arrays of a hex mesh (Hex_mesh, Point3, the hex's vertex
# order), below every other module.  Header-only.
add_library(hexcmap_core INTERFACE)
# Relative to this file, so that fuzz/ can use the module on its own.
target_include_directories(hexcmap_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
