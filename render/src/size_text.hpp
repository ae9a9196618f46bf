// "640x480": how the render messages write an image size.
#pragma once

#include <string>

namespace aerobull::render {

inline std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace aerobull::render
