// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   OutputPaths.h
 * @brief  Checks of a run's paths before any work: no output is the input or another
 *         output, and every output's folder can be written.
 *
 * Two paths name the same file when they reach one existing file (same device and inode,
 * so `./k.ply`, `$PWD/k.ply`, `sub/../k.ply`, a symlink and a hard link to `k.ply` are
 * all `k.ply`), or, for outputs that do not exist yet, when their canonical paths
 * (realpath of the folder, plus the name) are equal. String comparison would let
 * `solt-resample k.ply ./k.ply` replace its own input.
 */
#ifndef OutputPaths_h
#define OutputPaths_h

#include <string>
#include <utility>
#include <vector>

namespace solt_cli
{
/// A path as the user gave it and what the command line calls it ("OUTPUT", "--surface").
struct NamedPath
{
  std::string Role;
  std::string Path;
};

/// Whether `a` and `b` name the same file (see the file comment).
bool SameFile(const std::string& a, const std::string& b);

/// Throws UsageError (one line naming both paths) when an output is the input (or
/// another file read, e.g. { "the --reference file", path }) or two outputs are one
/// file; empty paths are skipped.
void CheckDistinctFiles(const NamedPath& input, const std::vector<NamedPath>& outputs);

/// Fails early (FileError) when the folder `path` would be written to does not exist or
/// is not writable, or when `path` itself is a directory.
void CheckWritable(const std::string& path);
}

#endif
