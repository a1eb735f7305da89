#pragma once

#include <stdexcept>

namespace vgyro::ui {

// A session file (or a stored column mapping) that cannot be read or written: what()
// names the file and the field.
class SessionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace vgyro::ui
