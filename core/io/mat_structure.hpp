#pragma once
// Checks a MAT file's element structure against its length before matio reads it. matio
// trusts the sizes, counts and dimensions it finds in the file, so a damaged file could
// make it read past a buffer, allocate gigabytes or load the missing data as zeros. After
// this check every element, sub-element, dimension and count of a v4 or v5/v7 file fits
// inside the bytes the file (or a compressed element's inflated stream) really has.
// v7.3 (HDF5) files are left to the HDF5 library.

#include <string>

namespace vgyro {

// Throws MatError naming the file and, when known, the variable, e.g.
// "FILE: variable 'x' truncated: needs 800 bytes, file has 512".
void checkMatStructure(const std::string& path);

} // namespace vgyro
