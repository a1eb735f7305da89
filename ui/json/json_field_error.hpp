#pragma once
// The error of vgyro's JSON files (sessions, remembered column mappings).

#include <stdexcept>

namespace vgyro::ui {

// A JSON file that cannot be read or written: what() names the file and the field.
class JsonFieldError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace vgyro::ui
