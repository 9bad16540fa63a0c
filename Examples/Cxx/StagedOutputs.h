// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   StagedOutputs.h
 * @brief  The output files of one solt-resample run, written under temporary names and
 *         renamed into place all together, or not at all.
 *
 * Each output is written to a new hidden file in its target's folder
 * (`.<name>.solt-<random>.tmp`, created with O_EXCL, so two spellings of one folder or a
 * second run never share a temporary file) through checked write(2) calls, then fsync'ed
 * and closed. A write error (full disk, file-size limit, I/O error) throws FileError
 * naming the user's path, not the temporary one, with the system's reason.
 *
 * Commit() renames every file to its target. A target that already exists is first
 * hard-linked to a hidden backup name, so when a later rename fails (a directory appeared
 * at its path, the folder became read-only) the earlier targets are restored to what they
 * were: a failed commit never deletes or replaces a file that existed before the run.
 * Cleanup (on failure, or when the set is destroyed uncommitted) only removes files this
 * process created, checked by device and inode before each unlink.
 */
#ifndef StagedOutputs_h
#define StagedOutputs_h

#include <memory>
#include <string>
#include <sys/types.h>
#include <vector>

namespace solt_cli
{
/// One output being written under its temporary name (see StagedOutputs::Open).
class StagedFile
{
public:
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();

  /// Appends bytes (buffered); throws FileError naming the target on a write error.
  void Write(const void* bytes, size_t size);
  void Write(const std::string& bytes) { this->Write(bytes.data(), bytes.size()); }
  /// Writes the buffer, fsyncs and closes; throws FileError. Commit() closes open files.
  void Close();

  const std::string& GetTarget() const { return this->Target; }

private:
  friend class StagedOutputs;
  StagedFile(const std::string& target, const std::string& temp, int fd);
  void Flush();
  [[noreturn]] void Fail(const char* what, int error);
  void RemoveTemporary();

  std::string Target, Temporary, Backup;
  int Descriptor = -1;
  dev_t Device = 0;
  ino_t Inode = 0;
  dev_t BackupDevice = 0;
  ino_t BackupInode = 0;
  bool TargetExisted = false;
  bool Renamed = false;
  std::vector<char> Buffer;
};

class StagedOutputs
{
public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  /// An uncommitted set removes its temporary files (and only those).
  ~StagedOutputs();

  /// Creates the temporary file of `target`; throws FileError naming `target`.
  StagedFile& Open(const std::string& target);
  /// Open(), Write() and Close() of a whole file.
  void Write(const std::string& target, const void* bytes, size_t size);

  /// Renames every staged file to its target, all or nothing; throws FileError naming the
  /// target that failed, after restoring the targets already renamed.
  void Commit();

private:
  void Rollback(size_t renamed);
  std::vector<std::unique_ptr<StagedFile>> Files;
  bool Committed = false;
};
}

#endif
