// SPDX-License-Identifier: BSD-3-Clause
#include "StagedOutputs.h"

#include "PointCloudTextReaders.h" // FileError

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace solt_cli
{
namespace
{
constexpr size_t BufferSize = 1 << 20;

//------------------------------------------------------------------------------
// The folder part of `path` ("" for a bare name) and its last component.
std::pair<std::string, std::string> SplitPath(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos)
  {
    return { std::string(), path };
  }
  return { path.substr(0, slash + 1), path.substr(slash + 1) };
}

//------------------------------------------------------------------------------
// A hidden name next to `target` that nothing else uses: `.<name>.solt-<12 random
// letters>.<suffix>`, the name cut to 64 bytes so a long target name stays under NAME_MAX.
std::string HiddenName(const std::string& target, const char* suffix)
{
  static std::mt19937_64 random(std::random_device{}() ^ static_cast<unsigned>(::getpid()));
  static const char letters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  const auto parts = SplitPath(target);
  std::string name = parts.first + "." + parts.second.substr(0, 64) + ".solt-";
  for (int k = 0; k < 12; ++k)
  {
    name += letters[random() % (sizeof(letters) - 1)];
  }
  return name + "." + suffix;
}

//------------------------------------------------------------------------------
// Unlinks `path` only when it still is the file (device, inode) this process made.
void RemoveIfOurs(const std::string& path, dev_t device, ino_t inode)
{
  struct stat info;
  if (!path.empty() && ::lstat(path.c_str(), &info) == 0 && info.st_dev == device &&
    info.st_ino == inode)
  {
    ::unlink(path.c_str());
  }
}

//------------------------------------------------------------------------------
// Makes the renames of a folder durable (best effort: not every file system allows it).
void SyncFolder(const std::string& target)
{
  const std::string folder = SplitPath(target).first;
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
}
}

//------------------------------------------------------------------------------
StagedFile::StagedFile(const std::string& target, const std::string& temp, int fd)
  : Target(target)
  , Temporary(temp)
  , Descriptor(fd)
{
  struct stat info;
  if (::fstat(fd, &info) == 0)
  {
    this->Device = info.st_dev;
    this->Inode = info.st_ino;
  }
  this->Buffer.reserve(BufferSize);
}

StagedFile::~StagedFile()
{
  if (this->Descriptor >= 0)
  {
    ::close(this->Descriptor);
  }
}

//------------------------------------------------------------------------------
void StagedFile::Fail(const char* what, int error)
{
  this->RemoveTemporary();
  throw FileError(this->Target + ": " + what + ": " + std::strerror(error));
}

void StagedFile::RemoveTemporary()
{
  if (this->Descriptor >= 0)
  {
    ::close(this->Descriptor);
    this->Descriptor = -1;
  }
  if (!this->Renamed)
  {
    RemoveIfOurs(this->Temporary, this->Device, this->Inode);
  }
  this->Buffer.clear();
}

//------------------------------------------------------------------------------
void StagedFile::Write(const void* bytes, size_t size)
{
  if (this->Descriptor < 0)
  {
    this->Fail("cannot be written", EBADF);
  }
  const char* data = static_cast<const char*>(bytes);
  while (size > 0)
  {
    const size_t room = BufferSize - this->Buffer.size();
    const size_t part = size < room ? size : room;
    this->Buffer.insert(this->Buffer.end(), data, data + part);
    data += part;
    size -= part;
    if (this->Buffer.size() == BufferSize)
    {
      this->Flush();
    }
  }
}

void StagedFile::Flush()
{
  const char* data = this->Buffer.data();
  size_t left = this->Buffer.size();
  while (left > 0)
  {
    // A short count is followed by the call that reports the error (EFBIG, ENOSPC).
    const ssize_t written = ::write(this->Descriptor, data, left);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      this->Fail("cannot be written", written < 0 ? errno : EIO);
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  this->Buffer.clear();
}

void StagedFile::Close()
{
  if (this->Descriptor < 0)
  {
    return;
  }
  this->Flush();
  if (::fsync(this->Descriptor) != 0 && errno != EINVAL && errno != EROFS)
  {
    this->Fail("cannot be written", errno);
  }
  const int fd = this->Descriptor;
  this->Descriptor = -1;
  if (::close(fd) != 0 && errno != EINTR)
  {
    this->Fail("cannot be written", errno);
  }
}

//------------------------------------------------------------------------------
StagedOutputs::~StagedOutputs()
{
  if (!this->Committed)
  {
    for (auto& file : this->Files)
    {
      file->RemoveTemporary();
      RemoveIfOurs(file->Backup, file->BackupDevice, file->BackupInode);
    }
  }
}

//------------------------------------------------------------------------------
StagedFile& StagedOutputs::Open(const std::string& target)
{
  for (int attempt = 0;; ++attempt)
  {
    const std::string temp = HiddenName(target, "tmp");
    // 0666 and the umask: the permissions a plain open() of the target would give.
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
    {
      this->Files.emplace_back(new StagedFile(target, temp, fd));
      return *this->Files.back();
    }
    if (errno != EEXIST || attempt == 100)
    {
      throw FileError(target + ": cannot be created: " + std::strerror(errno));
    }
  }
}

void StagedOutputs::Write(const std::string& target, const void* bytes, size_t size)
{
  StagedFile& file = this->Open(target);
  file.Write(bytes, size);
  file.Close();
}

//------------------------------------------------------------------------------
void StagedOutputs::Commit()
{
  for (auto& file : this->Files)
  {
    file->Close();
  }
  // What rename cannot replace fails before anything is renamed.
  struct stat info;
  for (auto& file : this->Files)
  {
    if (::stat(file->Target.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    {
      throw FileError(file->Target + ": cannot be written: it is a directory");
    }
  }
  // Existing targets keep a second name until the commit is complete.
  for (auto& file : this->Files)
  {
    if (::lstat(file->Target.c_str(), &info) != 0)
    {
      continue;
    }
    file->TargetExisted = true;
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      const std::string backup = HiddenName(file->Target, "old");
      if (::link(file->Target.c_str(), backup.c_str()) == 0)
      {
        file->Backup = backup;
        file->BackupDevice = info.st_dev;
        file->BackupInode = info.st_ino;
        break;
      }
      if (errno != EEXIST)
      {
        break; // no hard links here: this target cannot be restored, only kept
      }
    }
  }
  for (size_t f = 0; f < this->Files.size(); ++f)
  {
    StagedFile& file = *this->Files[f];
    if (std::rename(file.Temporary.c_str(), file.Target.c_str()) != 0)
    {
      const int error = errno;
      this->Rollback(f);
      throw FileError(file.Target + ": cannot be written: " +
        (error == EISDIR ? std::string("it is a directory") : std::strerror(error)));
    }
    file.Renamed = true;
  }
  for (auto& file : this->Files)
  {
    RemoveIfOurs(file->Backup, file->BackupDevice, file->BackupInode);
    SyncFolder(file->Target);
  }
  this->Committed = true;
}

//------------------------------------------------------------------------------
// Undoes the first `renamed` renames, last first: a target that existed gets its old file
// back (renamed from its backup name; without one, the new file stays rather than none),
// a new target is removed if it still is ours.
void StagedOutputs::Rollback(size_t renamed)
{
  for (size_t f = renamed; f-- > 0;)
  {
    StagedFile& file = *this->Files[f];
    if (!file.Backup.empty())
    {
      if (std::rename(file.Backup.c_str(), file.Target.c_str()) == 0)
      {
        file.Backup.clear();
      }
    }
    else if (!file.TargetExisted)
    {
      RemoveIfOurs(file.Target, file.Device, file.Inode);
    }
    file.Renamed = false;
  }
}
}
