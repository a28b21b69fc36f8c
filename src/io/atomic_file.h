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

// Output paths cannot be redirected (docs/reliability.md, "Output folders"): pmvs writes no file
// through a symbolic link. The folder named by --out may itself be a link (the user chose it);
// every file and folder pmvs makes inside it may not.

// Throws InputError "PATH: is a symbolic link; ..." when `path` is one (a missing path is fine).
void RefuseLink(const std::string& path);

// CheckWritableDir for a folder pmvs makes inside an output folder (frames/, runs/NNNNNN/): a link
// there is refused, so nothing is written through it.
void CheckOwnDir(const std::string& path);

// RefuseLink for every entry of the folder `dir` (nothing when it does not exist): a folder whose
// files pmvs writes by name (frames/, report/) holds no link in place of one of them.
void RefuseLinksIn(const std::string& dir);

// Opens (creating it, mode 0644) a file that pmvs writes in place (a log, a lock), with
// O_NOFOLLOW, and `flags` added (O_APPEND, O_RDWR instead of O_WRONLY). Refuses a link, anything
// but a regular file, and a file with a second hard link, before a byte of it is changed; with
// `truncate` it is then emptied. Returns the descriptor (O_CLOEXEC); throws InputError naming the
// file and `what` ("log", "lock").
int OpenOutputFile(const std::string& path, int flags, bool truncate, const std::string& what);

}  // namespace pmvs
