// The master's own output files (MSSP_STATS, MSSP_TRACE): checked before any work, written
// whole at the end to a temporary beside the target and renamed onto it, so that a failed
// write leaves the file that was there before as it was.
#pragma once

#include <string>

namespace mssp {

// Why `path` cannot be created or replaced, or "" when it can: the target (through any
// symbolic link) is a regular file or does not exist yet, its folder exists and takes a new
// file (tried: root ignores permission bits, a read-only mount does not).
std::string why_not_replaceable(const std::string& path);

// `path` as an absolute name with every symbolic link followed, also when the file does not
// exist yet (its folder's links followed): two paths of one file give the same name.
std::string resolved_path(const std::string& path);

// Writes `text` to a temporary beside the file `path` names and renames it onto it; on any
// failure removes the temporary and throws std::runtime_error "<what>: <path>: <reason>".
void replace_file(const std::string& path, const std::string& text, const std::string& what);

}  // namespace mssp
