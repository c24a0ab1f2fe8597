// SPDX-License-Identifier: Apache-2.0
#pragma once
// Output files that appear all at once or not at all: data goes to a
// temporary file next to the target and is renamed over it on commit().
// A run that fails half-way (exception, error return) therefore never leaves
// a truncated CSV that a later step could mistake for a complete result.
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>

namespace atmd {

class AtomicFile {
 public:
  // Opens "<target>.tmp.<pid>" for writing (binary: '\n' stays '\n').
  // Throws InputError if the target's directory does not exist, is not a
  // directory or is not writable. Creating directories is the caller's job.
  explicit AtomicFile(std::filesystem::path target);
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;

  std::ostream& stream() { return out_; }

  // Flushes, checks that every write succeeded and renames the temporary file
  // over the target. Throws InputError on failure (the temporary is removed
  // and an existing target is left untouched). Calling it twice is a logic
  // error (std::logic_error).
  void commit();

  bool committed() const { return committed_; }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
  bool active_ = true;  // false once moved from
};

// Writes `content` to `path` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// "<path>.tmp.<pid>": the temporary name used by AtomicFile (and by plot_png),
// in the same directory so that the final rename cannot cross file systems.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

}  // namespace atmd
