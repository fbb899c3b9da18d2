#pragma once
// Step 10 of the Pixy's colour connected components (docs/hardware.md §9): merging close boxes of
// signature and deleting boxes that lie inside another (blobs.cpp combine2() and combine()).
// Internal to vision/; detectBlocks() is the public entry point.
#include <span>

namespace zt::vision {

// A blob's box; all four sides inclusive (pixel columns left..right, rows top..bottom).
// signature 0 marks a box deleted by a merge, as the firmware zeroes its model field.
struct Box {
  int signature = 0;
  int left = 0;
  int right = 0;
  int top = 0;
  int bottom = 0;
};

// One combine2() pass over boxes of a single signature, in their list order. For each live box A
// and each later live box B, the first of these that holds merges B into A and deletes B:
//   B.left <= A.left   and A.left - B.right <= d    and B's top or bottom row lies in A's rows:
//                                                     A.left = B.left
//   B.right >= A.right and B.left - A.right <= d    (same row test):  A.right = B.right
//   B.top <= A.top     and A.top - B.bottom <= d    and B's left or right column lies in A's
//                                                     columns:        A.top = B.top
//   B.bottom >= A.bottom and B.top - A.bottom <= d  (same column test): A.bottom = B.bottom
// Only the facing edge moves, and A's edges used in the tests are those A had before this pass
// over B's began, exactly as the firmware. Overlapping boxes give negative distances and merge.
// Returns the number of boxes deleted; the caller repeats passes until it returns 0.
int mergeNearbyBoxes(std::span<Box> boxes, int merge_distance);

// combine(): for each pair of live boxes (any signature, as the firmware does not compare them),
// a box lying inside the other (edges inclusive) is deleted; of two equal boxes the later one.
// Returns the number of boxes deleted.
int removeEnclosedBoxes(std::span<Box> boxes);

}  // namespace zt::vision
