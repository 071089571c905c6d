// OpenVDB for the tests that use it directly (to compare bytes or forge damaged files).
// The library is built with delayed loading on (OpenVDB's CMake target defines it), which
// changes LeafBuffer's layout: match it here. Not a test file itself (the glob picks up
// *_test.cpp only).
#pragma once

#ifndef OPENVDB_USE_DELAYED_LOADING
#define OPENVDB_USE_DELAYED_LOADING
#endif
#include <openvdb/openvdb.h>
