// hexcmap/io/io.h -- everything the io module offers.
#pragma once

#include "hexcmap/io/atomic_file.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/input_error.h"
#include "hexcmap/io/medit.h"
#include "hexcmap/io/output_path.h"
#include "hexcmap/io/read_limits.h"
#include "hexcmap/io/read_mesh.h"
#include "hexcmap/io/read_report.h"
#include "hexcmap/io/vtk.h"
