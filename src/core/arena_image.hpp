#pragma once
// THE conversion between the arena frame and the pixels of an image shown full-screen on the TV.
// Arena frame: x along the screen's long edge (arena width), y along the short edge (arena height),
// origin at the screen's bottom-left corner, where the image's bottom-left pixel is shown.
// Pixels: as core/image.hpp, column x grows to the right and row 0 is the TOP row, so the arena's
// y = 0 edge is the image's last row. Continuous pixel coordinates: pixel (i, j) covers
// [i, i + 1) x [j, j + 1), so its centre is (i + 0.5, j + 0.5). Every other place calls these two.
namespace zt {

struct PixelPos {
  double x = 0.0;  // px, column, 0 = left edge of the image
  double y = 0.0;  // px, row, 0 = top edge of the image
};

struct ArenaPos {
  double x = 0.0;  // m
  double y = 0.0;  // m
};

PixelPos arenaToPixel(double x, double y, double arena_w, double arena_h, int width_px,
                      int height_px);
ArenaPos pixelToArena(double px, double py, double arena_w, double arena_h, int width_px,
                      int height_px);

}  // namespace zt
