#pragma once
// Step 8 of the Pixy's colour connected components (docs/hardware.md §9): the firmware's run-length
// blob assembler (blob.cpp, CBlobAssembler), one instance per signature. Internal to vision/;
// detectBlocks() is the public entry point.
//
// Runs arrive in raster order (rows top to bottom, runs left to right within a row). Each active
// blob keeps an attachment surface: the span from the first to the last column its runs covered on
// the most recent row it grew on. A run joins a blob when it overlaps that surface (inclusive
// columns); a run overlapping several surfaces merges those blobs. Note the surface is the hull of
// the row's runs, so a run under the gap of a U still joins the U. A blob that did not grow on the
// previous row is finished; blobs finished mid-frame whose bottom - top <= 1 are dropped there,
// as the firmware does. Finished blobs come out in the firmware's order: its linked-list merge
// sort by descending area, applied to its finished list, so even equal-area ties match.
#include <cstddef>
#include <vector>

namespace zt::vision {

// One horizontal run of same-signature pixels; columns start..end inclusive.
struct Run {
  int row = 0;
  int start = 0;
  int end = 0;
};

// Bounding box (inclusive on all four sides, as the firmware's CBlob) and pixel area (the sum of
// its runs' lengths, gap pixels bridged inside a run included).
struct AssembledBlob {
  int left = 0;
  int top = 0;
  int right = 0;
  int bottom = 0;
  int area = 0;
};

class BlobAssembler {
 public:
  // drop_short: blobs finished mid-frame with bottom - top <= 1 are dropped (the firmware
  // always does this; false keeps them for CccParams::drop_one_line_blobs = false).
  explicit BlobAssembler(bool drop_short = true) : drop_short_(drop_short) {}
  void add(const Run& run);
  // Ends the frame: every blob, descending area (firmware order). The assembler is then empty.
  std::vector<AssembledBlob> finish();

 private:
  struct Span {
    int row = kNoRow;
    int start = 0;
    int end = 0;
  };
  struct Blob {
    int left = 0;
    int top = 0;
    int right = 0;
    int area = 0;
    Span last;  // attachment surface: runs of the most recent completed row
    Span next;  // runs of the row being built
  };
  static constexpr int kNoRow = -1000;

  void startRow(int row);
  void advance();
  void refresh(std::size_t pos);
  void attach(Blob& b, const Run& run);
  static void assimilate(Blob& into, const Blob& from);
  static void promoteRow(Blob& b);
  static AssembledBlob boxOf(const Blob& b);

  std::vector<Blob> active_;    // left to right, as the firmware's activeBlobs list
  std::vector<Blob> finished_;  // in the order finished (the firmware prepends; see finish())
  std::size_t cur_ = 0;         // the firmware's currentBlob
  int row_ = kNoRow;
  bool drop_short_ = true;
};

}  // namespace zt::vision
