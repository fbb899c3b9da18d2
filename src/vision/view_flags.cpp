#include "vision/view_flags.hpp"

namespace zt::vision {

bool isLeft(const Block& b, int image_width) {
  return 2 * b.x - b.width < image_width;
}

bool isRight(const Block& b, int image_width) {
  return 2 * b.x + b.width > image_width;
}

ViewFlags sideFlags(const std::vector<Block>& blocks, int puck_sig, int robot_sig,
                    int image_width) {
  ViewFlags f;
  for (const Block& b : blocks) {
    if (b.signature == puck_sig) f.puck_left = f.puck_left || isLeft(b, image_width);
    if (b.signature == robot_sig) {
      f.robot_left = f.robot_left || isLeft(b, image_width);
      f.robot_right = f.robot_right || isRight(b, image_width);
    }
  }
  return f;
}

}  // namespace zt::vision
