#pragma once
// The Booleans the robot's controller reads from the Pixy's blocks (paper §II): a block is in the
// left half of the image when b_x - b_w / 2 < W / 2 and in the right half when
// b_x + b_w / 2 > W / 2; a block straddling the centre line is in both.
//
// Arithmetic is exact: both sides are doubled, so the tests are 2 x - w < W and 2 x + w > W on
// the integer block fields. A block whose left edge x - w/2 is exactly W/2 is therefore NOT left,
// and one whose right edge x + w/2 is exactly W/2 is NOT right.
#include <vector>

#include "vision/ccc.hpp"

namespace zt::vision {

struct ViewFlags {
  bool puck_left = false;    // some puck block is in the left half
  bool robot_left = false;   // some robot block is in the left half
  bool robot_right = false;  // some robot block is in the right half
  bool operator==(const ViewFlags&) const = default;
};

bool isLeft(const Block& b, int image_width = 320);
bool isRight(const Block& b, int image_width = 320);

// Blocks of other signatures are ignored. image_width W in block-space pixels (Pixy: 320).
ViewFlags sideFlags(const std::vector<Block>& blocks, int puck_sig, int robot_sig,
                    int image_width = 320);

}  // namespace zt::vision
