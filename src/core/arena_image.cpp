#include "core/arena_image.hpp"

namespace zt {

PixelPos arenaToPixel(double x, double y, double arena_w, double arena_h, int width_px,
                      int height_px) {
  return PixelPos{x / arena_w * width_px, (1.0 - y / arena_h) * height_px};
}

ArenaPos pixelToArena(double px, double py, double arena_w, double arena_h, int width_px,
                      int height_px) {
  return ArenaPos{px / width_px * arena_w, (1.0 - py / height_px) * arena_h};
}

}  // namespace zt
