// FFmpeg's text for one of its error codes, for the messages of the video code.
#pragma once

extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace render {

inline std::string av_error(int code) {
  char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buffer, sizeof buffer);
  return buffer;
}

}  // namespace render
