#pragma once
// The core's precompiled header (core/CMakeLists.txt, clang builds): every core library, and
// the tests, the fuzz targets and the CLI built on the core alone, reuse it. Eigen alone takes about 1.2 s to
// parse per translation unit, most of a small one's compile time.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>
