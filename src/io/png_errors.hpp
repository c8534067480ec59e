// libpng's error plumbing, shared by the PNG reader and writer. libpng reports an error
// through a callback that must not return: the callback keeps the message in a
// PngErrorSink and longjmps back to the caller's setjmp, which cleans libpng up and
// throws the message as strata::Error. Warnings are dropped.
#pragma once

#include <cstdio>

#include <png.h>

namespace strata::io {

struct PngErrorSink {
  char message[256] = "unknown libpng error";
};

/// png_create_*_struct's error callback; its error pointer must be a PngErrorSink.
inline void png_error_to_sink(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof(sink->message), "%s", message);
  png_longjmp(png, 1);
}

inline void png_ignore_warning(png_structp, png_const_charp) {}

}  // namespace strata::io
