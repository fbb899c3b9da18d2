#pragma once
// The Pixy's colour connected components ("CCC", firmware 2.0.19) on one block-space image:
// pixels -> signature hits -> horizontal runs -> blobs -> filtered, merged boxes -> blocks.
// Reference: docs/hardware.md §9 steps 5 and 7-13.
//
// Coordinates: x = column (0 = left), y = row (0 = top of the image); the input image IS the
// Pixy's 320 x 200 processing image (one pixel per Bayer quad), so the caller downsamples first.
// Other sizes are processed the same way.
//
// Conventions kept throughout: a blob's box has inclusive edges (left, top, right, bottom are the
// outermost pixel columns/rows it covers), exactly as the firmware's CBlob. Hence a blob covering
// columns 10..29 reports width = right - left = 19, and x = left + width / 2 = 19 (integer
// division), as blobs.cpp getBlock() computes them.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/image.hpp"
#include "vision/signature.hpp"

namespace zt::vision {

struct CccParams {
  // "Min brightness" parameter (0..0.5, default 0.1): pixels with R + G + B <
  // brightnessThreshold(min_brightness) (= 76 at 0.1) never hit a signature.
  float min_brightness = 0.1f;  // fraction of full scale 3 * 255
  // "Min block area" parameter, default 20 (blobs.h MIN_AREA): smaller blobs are dropped.
  int min_block_area = 20;  // px (run pixels, bridged gaps included)
  // blobs.h MAX_MERGE_DIST: boxes of one signature whose facing edges are this close merge.
  int merge_distance = 7;  // px, difference of inclusive edge coordinates
  // blobs.cpp runlengthAnalysis(): consecutive hits of one signature whose columns differ by at
  // most this many join one run (so up to 4 missed pixels are bridged).
  int run_merge_gap = 5;  // px, difference of hit columns
  // "Max blocks" parameter, clamped to blobs.h MAX_BLOBS = 100: cap on blobs over all signatures,
  // applied before box merging.
  int max_blocks = 100;  // blocks
  // "Max blocks per signature": the Blobs constructor default MAX_BLOBS_PER_MODEL = 20 (the
  // PixyMon parameter default is 1000; set that to mimic a Pixy with stock parameters). At most
  // this many of a signature's blobs, largest first, are considered, dropped ones included.
  int max_blocks_per_signature = 20;  // blocks
  // blobify(): blobs with bottom - top <= 1, i.e. one or two rows tall, are dropped.
  bool drop_one_line_blobs = true;
};

// One block as the Pixy sends it (blobs.cpp getBlock(); all in block-space pixels).
struct Block {
  int signature = 0;  // 1..7
  int x = 0;          // left + width / 2, 0..319
  int y = 0;          // top + height / 2, 0..199
  int width = 0;      // right - left (inclusive edges: one less than the pixel columns covered)
  int height = 0;     // bottom - top (likewise)
  bool operator==(const Block&) const = default;
};

// The firmware's pipeline, steps 5 and 7-12 (colour codes are not emulated):
//  1. Each pixel with R + G + B >= the brightness threshold hits the lowest-id signature whose
//     runtimeBox() contains its chroma strictly (the firmware's LUT also hands a pixel to the
//     lowest-numbered signature, and the M4 then tests that one signature exactly).
//  2. Per row, left to right: a hit extends the current run when it has the current run's
//     signature and lies <= run_merge_gap columns after the previous hit; otherwise the current
//     run ends and a new one starts. Non-hit pixels neither end nor extend a run.
//  3. Runs go to one BlobAssembler per signature (blob_assembler.hpp).
//  4. Per signature, in the assembler's descending-area order: the first
//     max_blocks_per_signature blobs are considered while fewer than max_blocks are kept; blobs
//     with area < min_block_area, or one or two rows tall, are dropped.
//  5. mergeNearbyBoxes() per signature until nothing merges, then removeEnclosedBoxes() over all
//     boxes (box_merge.hpp).
//  6. Output: signature 1's blocks in area order, then 2 ... 7.
// Throws std::invalid_argument for an image whose buffer does not match its size, or signature
// ids outside 1..7 or repeated.
std::vector<Block> detectBlocks(const ImageRgba8& img, const std::vector<Signature>& signatures,
                                const CccParams& params = {});

// A frame already classified: the signature each pixel hits (0 = none, else 1..7), row-major,
// row 0 at the top. What the geometric Pixy draws instead of rendering an image.
struct SignatureHits {
  int width = 0;   // px
  int height = 0;  // px
  std::vector<std::uint8_t> sig;
  // Every hit lies in rows first_row..last_row (the rows outside hold 0): a producer that knows
  // where it drew saves the scan of the empty rest. The defaults claim nothing.
  int first_row = 0;
  int last_row = std::numeric_limits<int>::max();
  // Likewise per row (empty, or one per row): row y's hits lie in columns [begin, end).
  struct Span {
    int begin = 0;  // px
    int end = 0;    // px, one past the last
  };
  std::vector<Span> row_spans = {};
};

// Step 1 alone: each pixel's signature (0 = none; the lowest id whose runtime box holds its
// chroma strictly, if R + G + B reaches the brightness threshold), as detectBlocks classifies.
// The chroma test is made on integers, exactly equal to the firmware's float division (see
// ccc.cpp); the classifier of the last signature set is kept per thread.
SignatureHits classifyPixels(const ImageRgba8& img, const std::vector<Signature>& signatures,
                             float min_brightness);

// detectBlocks from step 2 on (runs, blobs, filters, merging, order) for pre-classified pixels.
// Throws std::invalid_argument for a buffer that does not match its size or a value above 7.
std::vector<Block> detectBlocksInHits(const SignatureHits& hits, const CccParams& params = {});

}  // namespace zt::vision
