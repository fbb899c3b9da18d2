#include "vision/ccc.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "vision/blob_assembler.hpp"
#include "vision/box_merge.hpp"

namespace zt::vision {

namespace {

constexpr int kMaxBlobs = 100;  // blobs.h MAX_BLOBS: setParams() clamps "Max blocks" to it

// Runtime boxes by signature slot (id - 1); an empty slot never matches.
class PixelClassifier {
 public:
  PixelClassifier(const std::vector<Signature>& signatures, float min_brightness)
      : min_c_(brightnessThreshold(min_brightness)) {
    for (const Signature& s : signatures) {
      if (s.id < 1 || s.id > kNumSignatures) {
        throw std::invalid_argument("detectBlocks: signature id " + std::to_string(s.id) +
                                    " is outside 1..7");
      }
      auto& slot = boxes_[static_cast<std::size_t>(s.id - 1)];
      if (slot) {
        throw std::invalid_argument("detectBlocks: signature id " + std::to_string(s.id) +
                                    " appears twice");
      }
      slot = runtimeBox(s);
    }
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      if (boxes_[i]) {
        used_.push_back(i);
        bounds_[i] = integerBounds(*boxes_[i]);
      }
  }

  // 0 for no hit, else the lowest id whose box holds the pixel's chroma: what
  // chromaOf + containsStrictly give, from integer compares (see integerBounds).
  int classify(Rgba8 p) const {
    const int c = brightnessOf(p);
    if (c < min_c_) return 0;
    const int du = int{p.r} - int{p.g}, dv = int{p.b} - int{p.g};
    for (std::size_t i : used_) {
      const Bounds& b = bounds_[i][static_cast<std::size_t>(c)];
      if (b[0] <= du && du <= b[1] && b[2] <= dv && dv <= b[3]) return static_cast<int>(i) + 1;
    }
    return 0;
  }

 private:
  // Per brightness c = R + G + B (0..765): the integer R - G (and B - G) values whose chroma
  // float(R - G) / float(c) lies strictly inside the box's u (and v) range: [lo_u, hi_u, lo_v,
  // hi_v]. Division by a fixed c is monotonic in the numerator, so the integer test gives
  // exactly the firmware's float test without a division per pixel.
  using Bounds = std::array<int, 4>;
  static std::array<Bounds, 766> integerBounds(const ChromaBox& box) {
    std::array<Bounds, 766> t{};
    for (int c = 1; c <= 765; ++c) {
      const float fc = static_cast<float>(c);
      auto chroma = [fc](int d) { return static_cast<float>(d) / fc; };
      auto lowest = [&](float above) {  // smallest d in -255..256 with chroma(d) > above
        int d = std::clamp(static_cast<int>(std::floor(double(above) * c)) - 2, -255, 256);
        while (d <= 255 && chroma(d) <= above) ++d;
        return d;
      };
      auto highest = [&](float below) {  // largest d in -256..255 with chroma(d) < below
        int d = std::clamp(static_cast<int>(std::ceil(double(below) * c)) + 2, -256, 255);
        while (d >= -255 && chroma(d) >= below) --d;
        return d;
      };
      t[static_cast<std::size_t>(c)] = {lowest(box.u_min), highest(box.u_max), lowest(box.v_min),
                                        highest(box.v_max)};
    }
    return t;
  }

  int min_c_;
  std::array<std::optional<ChromaBox>, kNumSignatures> boxes_;
  std::vector<std::size_t> used_;  // slots with a box, in id order
  std::array<std::array<Bounds, 766>, kNumSignatures> bounds_{};
};

bool sameSignatures(const std::vector<Signature>& a, const std::vector<Signature>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Signature& x, const Signature& y) {
                      return x.id == y.id && x.u_min == y.u_min && x.u_max == y.u_max &&
                             x.v_min == y.v_min && x.v_max == y.v_max && x.range == y.range;
                    });
}

// The classifier of the last signature set this thread used: a camera asks with the same set
// every frame, and building the bounds costs ~20k float divisions.
const PixelClassifier& classifierFor(const std::vector<Signature>& signatures,
                                     float min_brightness) {
  struct Cache {
    std::vector<Signature> signatures;
    float min_brightness = 0.0f;
    std::unique_ptr<PixelClassifier> classifier;
  };
  thread_local Cache cache;
  if (!cache.classifier || cache.min_brightness != min_brightness ||
      !sameSignatures(cache.signatures, signatures)) {
    cache.classifier = std::make_unique<PixelClassifier>(signatures, min_brightness);
    cache.signatures = signatures;
    cache.min_brightness = min_brightness;
  }
  return *cache.classifier;
}

using Assemblers = std::vector<BlobAssembler>;  // by signature slot, id - 1

// Step 2 for one row: turns the row's hits into runs and hands them to their assemblers.
// sig_at(x) is the signature hit at column x of this row (0 = none).
// Columns are reported shifted by x_offset (sig_at(x) is column x_offset + x).
template <class SigAt>
void assembleRow(int width, int y, const SigAt& sig_at, int gap, Assemblers& assemblers,
                 int x_offset = 0) {
  int run_sig = 0;  // signature of the open run, 0 = none
  Run run{y, 0, 0};
  int prev_sig = 0;
  int prev_x = 0;
  const auto close = [&] {
    if (run_sig != 0) assemblers[static_cast<std::size_t>(run_sig - 1)].add(run);
    run_sig = 0;
  };
  for (int x = 0; x < width; ++x) {
    const int sig = sig_at(x);
    if (sig == 0) continue;
    const bool extends = sig == prev_sig && x - prev_x <= gap;  // implies run_sig == sig
    if (!extends) {
      close();
      run_sig = sig;
      run.start = x_offset + x;
    }
    run.end = x_offset + x;
    prev_sig = sig;
    prev_x = x;
  }
  close();
}

// Step 4 for one signature: appends its surviving blobs' boxes to `boxes`.
void selectBlobs(int sig, const std::vector<AssembledBlob>& blobs, const CccParams& params,
                 std::size_t max_total, std::vector<Box>& boxes) {
  const std::size_t per_sig =
      static_cast<std::size_t>(std::max(params.max_blocks_per_signature, 0));
  for (std::size_t k = 0; k < blobs.size() && k < per_sig && boxes.size() < max_total; ++k) {
    const AssembledBlob& b = blobs[k];
    if (b.area < params.min_block_area) continue;
    if (params.drop_one_line_blobs && b.bottom - b.top <= 1) continue;
    boxes.push_back(Box{sig, b.left, b.right, b.top, b.bottom});
  }
}

Block toBlock(const Box& b) {
  const int width = b.right - b.left;
  const int height = b.bottom - b.top;
  return Block{b.signature, b.left + width / 2, b.top + height / 2, width, height};
}

int checkedSig(std::uint8_t v) {
  if (v > kNumSignatures) throw std::invalid_argument("detectBlocksInHits: signature outside 0..7");
  return v;
}

bool wordIs(const std::uint8_t* p, std::uint64_t pattern) {
  std::uint64_t word;
  std::memcpy(&word, p, sizeof word);
  return word == pattern;
}
bool wordIsZero(const std::uint8_t* p) {
  return wordIs(p, 0);
}

// Step 2 for a row of pre-classified hits, a stretch of equal values at a time (a word at a time
// where it can): the same runs as assembleRow gives for run_merge_gap >= 1, since inside a
// stretch each hit follows the previous one by one column.
// Columns [x, w) only: the caller knows the row holds no hit outside them.
void assembleStretches(const std::uint8_t* row, std::size_t x, std::size_t w, int y, int gap,
                       Assemblers& assemblers) {
  int run_sig = 0;
  Run run{y, 0, 0};
  std::size_t prev_x = 0;  // last hit column of the open run
  while (x < w) {
    const std::uint8_t sig = static_cast<std::uint8_t>(checkedSig(row[x]));
    if (sig == 0) {
      while (x + 8 <= w && wordIsZero(row + x)) x += 8;
      while (x < w && row[x] == 0) ++x;
      continue;
    }
    const std::uint64_t pattern = 0x0101010101010101ull * sig;
    std::size_t e = x + 1;
    while (e + 8 <= w && wordIs(row + e, pattern)) e += 8;
    while (e < w && row[e] == sig) ++e;
    const bool extends = run_sig == sig && x - prev_x <= static_cast<std::size_t>(gap);
    if (!extends) {
      if (run_sig != 0) assemblers[static_cast<std::size_t>(run_sig - 1)].add(run);
      run_sig = sig;
      run.start = static_cast<int>(x);
    }
    run.end = static_cast<int>(e - 1);
    prev_x = e - 1;
    x = e;
  }
  if (run_sig != 0) assemblers[static_cast<std::size_t>(run_sig - 1)].add(run);
}

// Steps 4-6 on the assembled blobs of every signature.
std::vector<Block> blocksFrom(Assemblers& assemblers, const CccParams& params) {
  const std::size_t max_total =
      static_cast<std::size_t>(std::clamp(params.max_blocks, 0, kMaxBlobs));
  std::vector<Box> boxes;
  for (int sig = 1; sig <= kNumSignatures; ++sig) {
    const std::size_t first = boxes.size();
    selectBlobs(sig, assemblers[static_cast<std::size_t>(sig - 1)].finish(), params, max_total,
                boxes);
    const std::span<Box> own(boxes.begin() + static_cast<std::ptrdiff_t>(first), boxes.end());
    // Repeated as blobify() does: a box grown by one pass may now reach a box it missed.
    while (mergeNearbyBoxes(own, params.merge_distance) > 0) {
    }
  }
  removeEnclosedBoxes(boxes);

  std::vector<Block> blocks;
  for (const Box& b : boxes) {
    if (b.signature != 0) blocks.push_back(toBlock(b));
  }
  return blocks;
}

}  // namespace

std::vector<Block> detectBlocks(const ImageRgba8& img, const std::vector<Signature>& signatures,
                                const CccParams& params) {
  if (!img.valid()) {
    throw std::invalid_argument("detectBlocks: image buffer does not hold width x height pixels");
  }
  // Classified first, then step 2 on as for any hits (one scan of the buffer per row).
  return detectBlocksInHits(classifyPixels(img, signatures, params.min_brightness), params);
}

SignatureHits classifyPixels(const ImageRgba8& img, const std::vector<Signature>& signatures,
                             float min_brightness) {
  if (!img.valid()) {
    throw std::invalid_argument("classifyPixels: image buffer does not hold width x height pixels");
  }
  const PixelClassifier& classifier = classifierFor(signatures, min_brightness);
  SignatureHits hits;
  hits.width = img.width;
  hits.height = img.height;
  hits.sig.resize(img.rgba.size() / 4);
  const std::uint8_t* px = img.rgba.data();
  for (std::size_t i = 0; i < hits.sig.size(); ++i, px += 4)
    hits.sig[i] = static_cast<std::uint8_t>(classifier.classify(Rgba8{px[0], px[1], px[2], px[3]}));
  return hits;
}

std::vector<Block> detectBlocksInHits(const SignatureHits& hits, const CccParams& params) {
  if (hits.width < 0 || hits.height < 0 ||
      hits.sig.size() !=
          static_cast<std::size_t>(hits.width) * static_cast<std::size_t>(hits.height)) {
    throw std::invalid_argument("detectBlocksInHits: buffer does not hold width x height pixels");
  }
  if (!hits.row_spans.empty() && hits.row_spans.size() != static_cast<std::size_t>(hits.height))
    throw std::invalid_argument("detectBlocksInHits: row_spans does not hold one span per row");
  Assemblers assemblers(kNumSignatures, BlobAssembler(params.drop_one_line_blobs));
  const auto w = static_cast<std::size_t>(hits.width);
  const int last = std::min(hits.height - 1, hits.last_row);
  for (int y = std::max(0, hits.first_row); y <= last; ++y) {
    const std::uint8_t* row = hits.sig.data() + static_cast<std::size_t>(y) * w;
    if (params.run_merge_gap < 1) {  // every hit is its own run: the generic path
      assembleRow(
          hits.width, y, [&](int x) { return checkedSig(row[x]); }, params.run_merge_gap,
          assemblers);
      continue;
    }
    std::size_t begin = 0, end = w;
    if (!hits.row_spans.empty()) {
      const SignatureHits::Span& span = hits.row_spans.at(static_cast<std::size_t>(y));
      begin = static_cast<std::size_t>(std::clamp(span.begin, 0, hits.width));
      end = static_cast<std::size_t>(std::clamp(span.end, 0, hits.width));
    }
    assembleStretches(row, begin, std::max(begin, end), y, params.run_merge_gap, assemblers);
  }
  return blocksFrom(assemblers, params);
}

}  // namespace zt::vision
