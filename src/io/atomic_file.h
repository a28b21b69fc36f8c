// Files that are either wholly written or not there: a run interrupted mid-write leaves the old
// file (or none), never a torn one.
#pragma once
#include <string>
#include <string_view>

namespace pmvs {

// Writes `bytes` to a temporary file in the same folder, fsyncs it, then renames it over `path`
// (rename within one filesystem is atomic). Throws InputError naming the file on failure.
void WriteFileAtomic(const std::string& path, std::string_view bytes);

// Creates the folder (and its parents) if missing and checks that a file can be created in it,
// by creating and removing one. Call it before a run starts, so that a bad output folder fails
// at once rather than after minutes of simulation. Throws InputError naming the folder.
void CheckWritableDir(const std::string& path);

}  // namespace pmvs
