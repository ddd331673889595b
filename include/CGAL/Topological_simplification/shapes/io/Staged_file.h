// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Outputs that are never half-written: every writer writes under a
// temporary name beside its target (same folder, so same file system) and
// renames it over the target once complete, which POSIX makes atomic. A
// failed write removes the temporary file; an interrupted program removes
// it in its signal handler (remove_staged_files()). Either way the target is
// the old file or the new one, never a truncated one.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_STAGED_FILE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_STAGED_FILE_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The temporary files being written, for a signal handler: fixed slots of
// C strings, so that reading them needs no lock and no allocation.
struct Staged_registry
{
  static constexpr std::size_t slots = 64;
  std::array<std::atomic<const char*>, slots> paths{};
};

inline Staged_registry& staged_registry()
{
  static Staged_registry r;
  return r;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Removes the temporary files of every `Staged_file` being written.
/// Async-signal-safe: for a program's handler of `SIGINT` or `SIGTERM`, before
/// it ends (`topo_simplify` installs one; the library installs none).
inline void remove_staged_files() noexcept
{
#if defined(__unix__) || defined(__APPLE__)
  for(auto& slot : internal::staged_registry().paths)
    if(const char* p = slot.load())
      (void)::unlink(p);
#endif
}

/// \ingroup PkgTopologicalSimplificationShapes
/// One output file, written under a temporary name beside its target
/// (`.NAME.partPID-N` in the same folder) and renamed over the target by
/// `commit()` once complete; destroyed uncommitted, it removes the temporary
/// file. Every writer of the package uses it. A target that exists and is not
/// a regular file (a device, a pipe) is written in place.
class Staged_file
{
public:
  /// Stages `target`: nothing is created until `temporary()` is written.
  explicit Staged_file(const std::string& target) : target_(target)
  {
    // A device or a pipe (/dev/stdout) is written as it is: a rename
    // would replace it.
    std::error_code ec;
    const auto status = std::filesystem::status(target, ec);
    if(!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
      temporary_ = target;
      direct_ = true;
      return;
    }
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path t(target);
    std::string name = "." + t.filename().string() + ".part";
#if defined(__unix__) || defined(__APPLE__)
    name += std::to_string(::getpid());
#endif
    name += "-" + std::to_string(counter++);
    temporary_ = (t.parent_path() / name).string();
    for(auto& slot : internal::staged_registry().paths) {
      const char* empty = nullptr;
      if(slot.compare_exchange_strong(empty, temporary_.c_str())) {
        slot_ = &slot;
        break;
      }
    }
  }
  Staged_file(const Staged_file&) = delete;
  Staged_file& operator=(const Staged_file&) = delete;
  /// Removes the temporary file unless it was committed.
  ~Staged_file()
  {
    release();
    if(!committed_ && !direct_)
      std::remove(temporary_.c_str());
  }

  /// The file to write in the end.
  const std::string& target() const { return target_; }
  /// The file to write now.
  const std::string& temporary() const { return temporary_; }

  /// Renames the complete temporary file over the target. False (`errno`
  /// set) when the rename failed; the temporary file then goes.
  bool commit()
  {
    if(direct_)
      return committed_ = true;
    const bool ok = std::rename(temporary_.c_str(), target_.c_str()) == 0;
    const int error = errno;
    release();
    committed_ = ok;
    errno = error;
    return ok;
  }

private:
  void release()
  {
    if(slot_)
      slot_->store(nullptr);
    slot_ = nullptr;
  }

  std::string target_, temporary_;
  std::atomic<const char*>* slot_ = nullptr;
  bool committed_ = false;
  bool direct_ = false; // written in place (not a regular file)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Writes to `path` what `fill(out)` puts into a `std::ostream` (a report, a CSV, an SVG),
/// through a `Staged_file`: the target is the old file or the complete new one.
/// \throws Invalid_input "PATH: cannot open for writing: REASON" or "PATH: writing failed: REASON".
template <class Fill>
void write_staged_stream(const std::string& path, Fill&& fill)
{
  Staged_file staged(path);
  std::ofstream out(staged.temporary(), std::ios::binary);
  if(!out)
    throw Invalid_input(path + ": cannot open for writing: " + std::strerror(errno));
  fill(static_cast<std::ostream&>(out));
  out.close();
  if(!out || !staged.commit())
    throw Invalid_input(path + ": writing failed: " + std::strerror(errno));
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_STAGED_FILE_H
