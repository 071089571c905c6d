// GDAL reports errors through a handler that by default prints them on stderr. The library
// throws instead: while a GdalErrorScope lives, GDAL's messages are kept, not printed, and
// the last one goes into the exception the caller throws.
#pragma once

#include <string>

namespace plenoscene {

class GdalErrorScope {
 public:
  GdalErrorScope();   // quiet handler pushed, last error cleared
  ~GdalErrorScope();  // handler popped
  GdalErrorScope(const GdalErrorScope&) = delete;
  GdalErrorScope& operator=(const GdalErrorScope&) = delete;

  bool failed() const;              // an error (not a warning) was reported since the scope began
  std::string lastMessage() const;  // GDAL's last message, or "no message from GDAL"
};

}  // namespace plenoscene
