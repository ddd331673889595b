// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A file opened with libtiff whose messages are kept rather than printed:
// libtiff's first error becomes the problem of the package's exception, its
// warnings are dropped. With libtiff 4.5 and later the handlers belong to the
// handle; older versions only have process-wide handlers, which are then
// replaced once and report to the handle open on the calling thread.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TIFF_HANDLE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TIFF_HANDLE_H

#include <tiffio.h>

#include <cstdarg>
#include <cstdio>
#include <string>

#if defined(TIFFLIB_AT_LEAST)
#if TIFFLIB_AT_LEAST(4, 5, 0)
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TIFF_HANDLE_MESSAGES 1
#endif
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// libtiff's first error about one file, "module: message" (no module when
// it is the file's name, which the package's message gives already).
struct Tiff_messages
{
  std::string path, error;

  void add(const char* module, const char* format, va_list ap)
  {
    if(!error.empty())
      return;
    char text[512];
    std::vsnprintf(text, sizeof text, format, ap);
    error = (module && *module && path != module ? std::string(module) + ": " : std::string()) + text;
  }
};

#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_TIFF_HANDLE_MESSAGES
inline int tiff_error_to_messages(TIFF*, void* user, const char* module, const char* format, va_list ap)
{
  static_cast<Tiff_messages*>(user)->add(module, format, ap);
  return 1; // handled: libtiff prints nothing
}
inline int tiff_warning_dropped(TIFF*, void*, const char*, const char*, va_list) { return 1; }
#else
inline Tiff_messages*& thread_tiff_messages()
{
  thread_local Tiff_messages* messages = nullptr;
  return messages;
}
inline void tiff_error_to_thread(thandle_t, const char* module, const char* format, va_list ap)
{
  if(Tiff_messages* m = thread_tiff_messages())
    m->add(module, format, ap);
}
#endif

// A TIFF file open for reading ("r") or writing ("w", or "w8" for BigTIFF).
// `ok()` is false when libtiff could not open it; `error()` says why.
class Tiff_handle
{
public:
  Tiff_handle(const std::string& path, const char* mode)
  {
    messages_.path = path;
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_TIFF_HANDLE_MESSAGES
    TIFFOpenOptions* o = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(o, tiff_error_to_messages, &messages_);
    TIFFOpenOptionsSetWarningHandlerExtR(o, tiff_warning_dropped, nullptr);
    tif_ = TIFFOpenExt(path.c_str(), mode, o);
    TIFFOpenOptionsFree(o);
#else
    static const bool quiet = [] {
      TIFFSetErrorHandler(nullptr);
      TIFFSetWarningHandler(nullptr);
      TIFFSetErrorHandlerExt(tiff_error_to_thread);
      return true;
    }();
    (void)quiet;
    previous_ = thread_tiff_messages();
    thread_tiff_messages() = &messages_;
    tif_ = TIFFOpen(path.c_str(), mode);
#endif
  }
  Tiff_handle(const Tiff_handle&) = delete;
  Tiff_handle& operator=(const Tiff_handle&) = delete;
  ~Tiff_handle()
  {
    close();
#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TIFF_HANDLE_MESSAGES
    thread_tiff_messages() = previous_;
#endif
  }

  bool ok() const { return tif_ != nullptr; }
  TIFF* get() const { return tif_; }
  // libtiff's first error, or `otherwise` when it gave none.
  std::string error(const std::string& otherwise) const { return messages_.error.empty() ? otherwise : messages_.error; }
  bool has_error() const { return !messages_.error.empty(); }

  // Closes the file (writing what is pending); false when libtiff reported an error.
  bool close()
  {
    if(tif_)
      TIFFClose(tif_);
    tif_ = nullptr;
    return messages_.error.empty();
  }

private:
  TIFF* tif_ = nullptr;
  Tiff_messages messages_;
#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TIFF_HANDLE_MESSAGES
  Tiff_messages* previous_ = nullptr;
#endif
};

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TIFF_HANDLE_H
