// SPDX-License-Identifier: Apache-2.0
#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "io/errors.hpp"

namespace atmd {
namespace fs = std::filesystem;

namespace {

// Checks the directory up front so the user gets "directory does not exist"
// instead of a bare "cannot open" from the stream.
void check_directory(const fs::path& target) {
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    throw InputError(target.string() + ": cannot write: directory '" + dir.string() +
                     "' does not exist");
  }
  if (!fs::is_directory(st)) {
    throw InputError(target.string() + ": cannot write: '" + dir.string() + "' is not a directory");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(target.string() + ": cannot write: directory '" + dir.string() +
                     "' is not writable (" + std::strerror(errno) + ")");
  }
  if (fs::is_directory(target, ec)) {
    throw InputError(target.string() + ": cannot write: it is a directory");
  }
}

}  // namespace

fs::path temporary_sibling(const fs::path& path) {
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  check_directory(target_);
  temp_ = temporary_sibling(target_);
  errno = 0;
  out_.open(temp_, std::ios::out | std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int err = errno;
    throw InputError(target_.string() + ": cannot create temporary file '" + temp_.string() + "'" +
                     (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
  }
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)),
      temp_(std::move(other.temp_)),
      out_(std::move(other.out_)),
      committed_(other.committed_),
      active_(other.active_) {
  other.active_ = false;
}

AtomicFile::~AtomicFile() {
  if (active_ && !committed_) discard();
}

void AtomicFile::discard() noexcept {
  try {
    out_.close();
  } catch (...) {
  }
  std::error_code ec;
  fs::remove(temp_, ec);  // best effort: nothing useful to do on failure
}

void AtomicFile::commit() {
  if (!active_ || committed_) {
    throw std::logic_error("AtomicFile::commit: " + target_.string() +
                           " was already committed, failed or moved from");
  }
  out_.flush();
  const bool write_ok = static_cast<bool>(out_);
  out_.close();
  if (!write_ok || out_.fail()) {
    discard();
    active_ = false;  // the temporary is gone: nothing left for the destructor
    throw InputError(target_.string() + ": write failed (disk full or I/O error?)");
  }
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) {
    discard();
    active_ = false;
    throw InputError(target_.string() + ": cannot replace file: " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace atmd
