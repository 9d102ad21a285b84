// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "mavlink_gen/services/ParamServer.hpp"

// kestrel's parameters on disk in QGroundControl's `.params` format, so a ground station can load
// the file kestrel saves and kestrel can load one QGroundControl saved:
//   # Onboard parameters for Vehicle 1            ('#' lines are comments)
//   # Vehicle-Id Component-Id Name Value Type
//   1<TAB>191<TAB>KST_K1<TAB>1.5<TAB>9            (Type is the MAV_PARAM_TYPE number)
// Loading goes through the server's checked set path; a bad line is reported by number and its
// parameter keeps its current value. Rows of other components (a whole-vehicle file) are skipped;
// the vehicle id column is not checked, as QGroundControl also loads a file saved from another
// system id. Saving is atomic: temporary file, fsync, rename.
namespace hal::params {

struct ParamFileError {
    size_t line = 0;  // 1-based; 0 for the file as a whole
    std::string message;
};

struct ParamLoadResult {
    bool opened = false;
    size_t applied = 0;           // rows set (value changed or not)
    size_t other_components = 0;  // rows for another component (a whole-vehicle file): skipped
    std::vector<ParamFileError> errors;
};

// "path:line: message", one per error, for the log.
std::string describe(const ParamFileError& e, const std::string& path);

// Reads rows from `in` into the server. Rows refused only by the server's whole-struct check are
// retried after the others, so a file may raise a limit and the value that needs it in any order.
ParamLoadResult loadParams(std::istream& in, mavlink_gen::services::ParamServer& server);
// Opens and loads a file, then marks the server saved (its values are what the file says). A file
// that cannot be opened gives opened = false and one error at line 0; defaults stay.
ParamLoadResult loadParamFile(const std::string& path, mavlink_gen::services::ParamServer& server);

struct ParamFileHeader {
    std::string stack = "kestrel";
    std::string vehicle = "Onboard computer";
    std::string version;       // written when not empty
    std::string git_revision;  // written when not empty
};

// The file text: QGroundControl's header, then one row per parameter sorted by name as QGC does.
// REAL32 values use 9 significant digits (exactly the float back), integers plain decimal.
std::string formatParams(const mavlink_gen::services::ParamServer& server, const ParamFileHeader& header = {});

// Atomic save: a temporary file in the same folder, fsync, rename over path, fsync the folder.
// An existing file keeps its permission bits; a new one gets 0644. On failure the old file is
// untouched, the temporary is removed, and *error says what failed.
bool saveParamFile(const std::string& path, const mavlink_gen::services::ParamServer& server,
                   std::string* error, const ParamFileHeader& header = {});

}  // namespace hal::params
