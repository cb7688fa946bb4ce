// hexcp — mesh core: files.
//
// In:  MEDIT .mesh (ASCII; Vertices, Quadrilaterals, Hexahedra; 1-based;
//      keywords case-insensitive; '#' comments and blank lines allowed;
//      Dimension must be 3; the file must end with End, so that a file cut
//      short at a section boundary is not read as whole), Wavefront .obj and
//      .off quad surfaces. A UTF-8 byte-order mark at the start is skipped.
// Out: MEDIT .mesh and VTK legacy .vtk (unstructured grid, ASCII).
// Every error is an InputError "file:line: message". Every output is
// written to a temporary file in the same directory and renamed over the
// target, so a killed run never leaves half a file.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

enum class MeshFormat { Medit, Obj, Off, Vtk };

/// Format from the file name's extension (.mesh, .obj, .off, .vtk; case-
/// insensitive). Throws InputError for anything else.
MeshFormat format_of(const std::string& path);

/// Reads any supported input format (by extension). Throws InputError.
MeshData read_mesh(const std::string& path);

MeshData read_medit(std::istream& in, const std::string& name);
MeshData read_obj(std::istream& in, const std::string& name);
MeshData read_off(std::istream& in, const std::string& name);

void write_medit(std::ostream& out, const MeshData& m);
void write_vtk(std::ostream& out, const MeshData& m);

/// Writes `m` to `path` in the format of its extension (.mesh or .vtk),
/// atomically. Throws InputError if the format cannot be written.
void write_mesh(const std::string& path, const MeshData& m);

/// Writes a file atomically: `fill` writes into a temporary file beside
/// `path` (named PATH.tmp.PID.N), which is then renamed over `path`. Throws
/// std::runtime_error on I/O failure (the temporary file is removed).
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

// ---------------------------------------------------------------------------
// Path arguments: each check throws naming the path.

/// `path` exists, is a regular file (not a directory, a device or a pipe)
/// and can be opened for reading; throws InputError otherwise.
void check_input_file(const std::string& path);
/// `path` is absent or a regular file, in a folder that exists; throws
/// std::runtime_error ("cannot write") otherwise.
void check_output_file(const std::string& path);
/// `path` is absent (it will be created) or a directory; throws InputError
/// otherwise.
void check_output_dir(const std::string& path);

/// What remove_stale_temporaries() found.
struct TemporaryFiles {
  int removed = 0;  ///< left by processes no longer running, removed
  int running = 0;  ///< of processes still running, left alone
  std::vector<std::string> notes;  ///< one line per file, naming it
};

/// Removes the temporary files of write_atomically() that a process no
/// longer running (a killed run) left in `dir`, for targets whose name
/// starts with `prefix`; those of a process still running are left alone.
TemporaryFiles remove_stale_temporaries(const std::string& dir, const std::string& prefix);

}  // namespace hexcp
