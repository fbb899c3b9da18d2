#include "vision/blob_assembler.hpp"

#include <algorithm>
#include <deque>
#include <utility>

namespace zt::vision {

namespace {

using BlobList = std::deque<AssembledBlob>;

// MergeLists(): up to `run` blobs from each list into `out`, larger area first; a tie (or a
// larger blob in `a`) takes from `a`.
void mergeRuns(BlobList& a, BlobList& b, BlobList& out, std::size_t run) {
  std::size_t na = run;
  std::size_t nb = run;
  while (true) {
    const bool can_a = na > 0 && !a.empty();
    const bool can_b = nb > 0 && !b.empty();
    if (can_a && !(can_b && b.front().area > a.front().area)) {
      out.push_back(a.front());
      a.pop_front();
      --na;
    } else if (can_b) {
      out.push_back(b.front());
      b.pop_front();
      --nb;
    } else {
      return;
    }
  }
}

// SortFinished(): split the list in halves (the first half gets n / 2, or everything when n is
// 1), then bottom-up merge passes that alternate their output between two lists. It is not a
// stable sort, so it is reproduced rather than replaced by std::stable_sort.
std::vector<AssembledBlob> firmwareAreaSort(std::vector<AssembledBlob> list) {
  // With fewer than two blobs (most signatures, most frames) the second half is empty, no merge
  // pass runs and the list comes back as it was: returned at once, without building the deques.
  if (list.size() < 2) return list;
  const std::size_t half = list.size() / 2;
  BlobList a(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(half));
  BlobList b(list.begin() + static_cast<std::ptrdiff_t>(half), list.end());
  for (std::size_t run = 1; !b.empty(); run *= 2) {
    BlobList out_a;
    BlobList out_b;
    while (!a.empty() || !b.empty()) {
      mergeRuns(a, b, out_a, run);
      mergeRuns(a, b, out_b, run);
    }
    a = std::move(out_a);
    b = std::move(out_b);
  }
  return std::vector<AssembledBlob>(a.begin(), a.end());
}

}  // namespace

void BlobAssembler::add(const Run& run) {
  if (run.row != row_) startRow(run.row);
  while (cur_ < active_.size()) {
    Blob& b = active_[cur_];
    if (run.start > b.last.end) {  // entirely right of this surface: look further right
      advance();
      continue;
    }
    if (run.end < b.last.start) break;  // entirely left of it: a new blob
    attach(b, run);
    // The run may reach the next blobs' surfaces too: they become one blob.
    while (cur_ + 1 < active_.size() && run.end >= active_[cur_ + 1].last.start) {
      assimilate(active_[cur_], active_[cur_ + 1]);
      active_.erase(active_.begin() + static_cast<std::ptrdiff_t>(cur_ + 1));
      refresh(cur_ + 1);
    }
    return;
  }
  Blob fresh;
  fresh.left = run.start;
  fresh.top = run.row;
  fresh.right = run.end;
  attach(fresh, run);
  active_.insert(active_.begin() + static_cast<std::ptrdiff_t>(cur_), fresh);
  ++cur_;  // the current blob stays the one the run was compared with
}

std::vector<AssembledBlob> BlobAssembler::finish() {
  // EndFrame(): every active blob to the finished list, without the height check.
  for (Blob& b : active_) {
    promoteRow(b);
    finished_.push_back(b);
  }
  active_.clear();
  // The firmware prepends to its finished list, so its list is our finishing order reversed.
  std::vector<AssembledBlob> list;
  list.reserve(finished_.size());
  for (auto it = finished_.rbegin(); it != finished_.rend(); ++it) list.push_back(boxOf(*it));
  finished_.clear();
  cur_ = 0;
  row_ = kNoRow;
  return firmwareAreaSort(std::move(list));
}

// RewindCurrent(): a new row starts the scan at the leftmost blob. Like the firmware, a blob is
// brought up to date (and finished if stale) only when the scan reaches it or its left neighbour.
void BlobAssembler::startRow(int row) {
  row_ = row;
  cur_ = 0;
  refresh(0);
  if (!active_.empty()) refresh(1);
}

// AdvanceCurrent().
void BlobAssembler::advance() {
  ++cur_;
  if (cur_ < active_.size()) refresh(cur_ + 1);
}

// BlobNewRow(): the blob at `pos` moves its last row's runs into its surface; if it has not grown
// on the row above the current one it is finished (kept only when bottom - top > 1), and the
// blob that slides into `pos` is checked in turn.
void BlobAssembler::refresh(std::size_t pos) {
  while (pos < active_.size()) {
    Blob& b = active_[pos];
    promoteRow(b);
    if (row_ - b.last.row <= 1) return;
    if (!drop_short_ || b.last.row - b.top > 1) finished_.push_back(b);
    active_.erase(active_.begin() + static_cast<std::ptrdiff_t>(pos));
  }
}

void BlobAssembler::attach(Blob& b, const Run& run) {
  b.left = std::min(b.left, run.start);
  b.top = std::min(b.top, run.row);
  b.right = std::max(b.right, run.end);
  if (b.next.row == kNoRow) {
    b.next = Span{run.row, run.start, run.end};
  } else {
    b.next.end = run.end;  // runs come left to right: the surface grows to the right
  }
  b.area += run.end - run.start + 1;
}

// Assimilate(): `from` has no runs on the current row (it lies right of the run that bridges).
void BlobAssembler::assimilate(Blob& into, const Blob& from) {
  into.area += from.area;
  into.left = std::min(into.left, from.left);
  into.top = std::min(into.top, from.top);
  into.right = std::max(into.right, from.right);
  into.last.end = std::max(into.last.end, from.last.end);
}

// NewRow().
void BlobAssembler::promoteRow(Blob& b) {
  if (b.next.row != kNoRow) {
    b.last = b.next;
    b.next.row = kNoRow;
  }
}

AssembledBlob BlobAssembler::boxOf(const Blob& b) {
  return AssembledBlob{b.left, b.top, b.right, b.last.row, b.area};
}

}  // namespace zt::vision
