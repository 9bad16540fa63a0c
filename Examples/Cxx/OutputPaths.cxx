// SPDX-License-Identifier: BSD-3-Clause
#include "OutputPaths.h"

#include "PointCloudTextReaders.h" // FileError
#include "ResampleOptions.h"       // UsageError

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <sys/stat.h>
#include <unistd.h>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
// The folder `path` is in, as written ("." for a bare name), and its last component;
// trailing slashes are not part of the name.
std::pair<std::string, std::string> FolderAndName(std::string path)
{
  while (path.size() > 1 && path.back() == '/')
  {
    path.pop_back();
  }
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
  {
    return { ".", path };
  }
  return { slash == 0 ? std::string("/") : path.substr(0, slash), path.substr(slash + 1) };
}

std::string RealPath(const std::string& path)
{
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (!resolved)
  {
    return std::string();
  }
  std::string out = resolved;
  std::free(resolved);
  return out;
}

//------------------------------------------------------------------------------
// What a path reaches: an existing file's device and inode, and a canonical path (empty
// when its folder cannot be resolved: such an output fails CheckWritable anyway).
struct Identity
{
  bool Exists = false;
  dev_t Device = 0;
  ino_t Inode = 0;
  std::string Canonical;
};

Identity Identify(std::string path)
{
  Identity id;
  struct stat info;
  for (int depth = 0; depth < 40; ++depth)
  {
    if (::stat(path.c_str(), &info) == 0)
    {
      id.Exists = true;
      id.Device = info.st_dev;
      id.Inode = info.st_ino;
      id.Canonical = RealPath(path);
      return id;
    }
    // A dangling symlink: what a write through it would create.
    char link[PATH_MAX];
    const ssize_t length = ::readlink(path.c_str(), link, sizeof(link) - 1);
    if (length <= 0)
    {
      break;
    }
    const std::string target(link, static_cast<size_t>(length));
    path = target[0] == '/' ? target : FolderAndName(path).first + "/" + target;
  }
  const auto parts = FolderAndName(path);
  const std::string folder = RealPath(parts.first);
  if (!folder.empty() && parts.second != "." && parts.second != "..")
  {
    id.Canonical = folder + (folder == "/" ? "" : "/") + parts.second;
  }
  return id;
}

bool Same(const Identity& a, const Identity& b)
{
  if (a.Exists && b.Exists)
  {
    return a.Device == b.Device && a.Inode == b.Inode;
  }
  return !a.Canonical.empty() && a.Canonical == b.Canonical;
}
}

//------------------------------------------------------------------------------
bool SameFile(const std::string& a, const std::string& b)
{
  return Same(Identify(a), Identify(b));
}

//------------------------------------------------------------------------------
void CheckDistinctFiles(const NamedPath& input, const std::vector<NamedPath>& outputs)
{
  const Identity in = Identify(input.Path);
  std::vector<std::pair<const NamedPath*, Identity>> seen;
  for (const NamedPath& output : outputs)
  {
    if (output.Path.empty())
    {
      continue;
    }
    const Identity id = Identify(output.Path);
    if (Same(id, in))
    {
      throw UsageError(output.Role + " '" + output.Path + "' is " + input.Role + " '" +
        input.Path + "' under another name; it would be overwritten");
    }
    for (const auto& other : seen)
    {
      if (Same(id, other.second))
      {
        throw UsageError(output.Role + " '" + output.Path + "' and " + other.first->Role + " '" +
          other.first->Path + "' are the same file");
      }
    }
    seen.emplace_back(&output, id);
  }
}

//------------------------------------------------------------------------------
void CheckWritable(const std::string& path)
{
  const std::string dir = FolderAndName(path).first;
  struct stat info;
  if (::stat(dir.c_str(), &info) != 0)
  {
    throw FileError(path + ": cannot be written: the folder " + dir + " does not exist");
  }
  if (!S_ISDIR(info.st_mode))
  {
    throw FileError(path + ": cannot be written: " + dir + " is not a folder");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
  {
    throw FileError(path + ": cannot be written: the folder " + dir + " is not writable");
  }
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    throw FileError(path + ": cannot be written: it is a directory");
  }
}
}
