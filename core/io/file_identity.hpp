#pragma once
// Whether two paths name one file, so a writer can refuse to replace its own input.

#include <string>

namespace vgyro {

// True when a and b both exist and are the same file: same device and inode, so hard
// links, symbolic links and different spellings of one path all count.
bool isSameFile(const std::string& a, const std::string& b);

} // namespace vgyro
