#include "vision/box_merge.hpp"

namespace zt::vision {

namespace {

bool rowsTouch(const Box& a, const Box& b) {
  return (a.top <= b.top && b.top <= a.bottom) || (a.top <= b.bottom && b.bottom <= a.bottom);
}

bool columnsTouch(const Box& a, const Box& b) {
  return (a.left <= b.left && b.left <= a.right) || (a.left <= b.right && b.right <= a.right);
}

bool encloses(const Box& outer, const Box& inner) {
  return outer.left <= inner.left && outer.right >= inner.right && outer.top <= inner.top &&
         outer.bottom >= inner.bottom;
}

// Tries to merge b into `into`, judged against a0 (into's edges before this pass over b's).
bool mergeInto(Box& into, const Box& a0, const Box& b, int d) {
  if (b.left <= a0.left && a0.left - b.right <= d && rowsTouch(a0, b)) {
    into.left = b.left;
  } else if (b.right >= a0.right && b.left - a0.right <= d && rowsTouch(a0, b)) {
    into.right = b.right;
  } else if (b.top <= a0.top && a0.top - b.bottom <= d && columnsTouch(a0, b)) {
    into.top = b.top;
  } else if (b.bottom >= a0.bottom && b.top - a0.bottom <= d && columnsTouch(a0, b)) {
    into.bottom = b.bottom;
  } else {
    return false;
  }
  return true;
}

}  // namespace

int mergeNearbyBoxes(std::span<Box> boxes, int merge_distance) {
  int deleted = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].signature == 0) continue;
    const Box a0 = boxes[i];
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (boxes[j].signature == 0) continue;
      if (mergeInto(boxes[i], a0, boxes[j], merge_distance)) {
        boxes[j].signature = 0;
        ++deleted;
      }
    }
  }
  return deleted;
}

int removeEnclosedBoxes(std::span<Box> boxes) {
  int deleted = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].signature == 0) continue;
    const Box a = boxes[i];
    // Like the firmware, the scan over j goes on with a's box even after a itself was deleted.
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (boxes[j].signature == 0) continue;
      if (encloses(a, boxes[j])) {
        boxes[j].signature = 0;
        ++deleted;
      } else if (encloses(boxes[j], a) && boxes[i].signature != 0) {
        boxes[i].signature = 0;
        ++deleted;
      }
    }
  }
  return deleted;
}

}  // namespace zt::vision
