#include "tools/aar_bench/frame_tally.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace aar::bench {

void FrameTally::Add(std::uint64_t frame) noexcept {
  if (received_ > 0 && frame <= last_) {
    ++reordered_;
    return;
  }
  if (received_ > 0 && frame > last_ + 1) {
    lost_ += frame - last_ - 1;
    if (gaps_.size() < kMaxFrameGaps) gaps_.push_back({last_ + 1, frame - 1});
  }
  if (received_ == 0) first_ = frame;
  last_ = frame;
  ++received_;
}

std::vector<std::uint64_t> RecordedFrames(const std::filesystem::path& csv) {
  std::vector<std::uint64_t> frames;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    unsigned long long frame = 0;
    if (std::sscanf(line.c_str(), "%llu,", &frame) == 1) frames.push_back(frame);
  }
  return frames;
}

ReaderLosses CompareReaders(const std::vector<FrameGap>& gaps, std::vector<std::uint64_t> recorded,
                            std::uint64_t first, std::uint64_t last) {
  ReaderLosses r;
  if (first > last) return r;
  std::sort(recorded.begin(), recorded.end());
  recorded.erase(std::unique(recorded.begin(), recorded.end()), recorded.end());
  const auto lo = std::lower_bound(recorded.begin(), recorded.end(), first);
  const auto hi = std::upper_bound(recorded.begin(), recorded.end(), last);
  r.recorder_received = static_cast<std::uint64_t>(hi - lo);
  r.recorder_lost = last - first + 1 - r.recorder_received;
  for (const FrameGap& g : gaps) {
    for (std::uint64_t f = std::max(g.first, first); f <= std::min(g.last, last); ++f) {
      if (!std::binary_search(lo, hi, f)) ++r.lost_by_both;
    }
  }
  return r;
}

}  // namespace aar::bench
