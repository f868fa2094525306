#pragma once
/// \file
/// The soak's frame accounting (aar_bench soak): a reader's tally of the HoseState frame numbers
/// it received (lost frames kept as ranges, reordered ones counted), the frame column of an
/// aar_recorder log, and the comparison of the two readers over one window, which tells a frame
/// the node never delivered (missing at both) from one lost inside one reader process.
/// No DDS here: the listener that feeds the tally is in main.cpp.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace aar::bench {

/// A run of frames [first, last] that one reader did not receive [-].
struct FrameGap {
  std::uint64_t first = 0;  ///< first missing frame [-]
  std::uint64_t last = 0;   ///< last missing frame [-]
};

/// Gap ranges a tally keeps; more are counted in `lost` but not listed [-].
inline constexpr std::size_t kMaxFrameGaps = 4096;

/// One reader's frames in arrival order. Add() allocates nothing (the gap list is reserved at
/// construction).
class FrameTally {
 public:
  FrameTally() { gaps_.reserve(kMaxFrameGaps); }

  /// Takes frame number `frame` [-]: a frame at or below the last one is reordered, a jump past
  /// last + 1 loses the frames between.
  void Add(std::uint64_t frame) noexcept;

  [[nodiscard]] std::uint64_t received() const noexcept { return received_; }    ///< [-]
  [[nodiscard]] std::uint64_t lost() const noexcept { return lost_; }            ///< [-]
  [[nodiscard]] std::uint64_t reordered() const noexcept { return reordered_; }  ///< [-]
  [[nodiscard]] std::uint64_t first() const noexcept { return first_; }  ///< first frame [-]
  [[nodiscard]] std::uint64_t last() const noexcept { return last_; }    ///< last frame [-]
  /// The lost frames as ranges, in order (at most kMaxFrameGaps).
  [[nodiscard]] const std::vector<FrameGap>& gaps() const noexcept { return gaps_; }

 private:
  std::uint64_t received_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t reordered_ = 0;
  std::uint64_t first_ = 0;
  std::uint64_t last_ = 0;
  std::vector<FrameGap> gaps_;
};

/// The frame column (the first) of an aar_recorder hose_state.csv, in the order written; rows
/// that do not start with a number are skipped; empty when the file cannot be read.
std::vector<std::uint64_t> RecordedFrames(const std::filesystem::path& csv);

/// What two reader processes saw of frames [first, last].
struct ReaderLosses {
  std::uint64_t recorder_received = 0;  ///< distinct frames of the window in the log [-]
  std::uint64_t recorder_lost = 0;      ///< frames of the window missing from the log [-]
  std::uint64_t lost_by_both = 0;       ///< frames of `gaps` also missing from the log [-]
};

/// Compares one reader's gaps with another's log (`recorded`, any order, duplicates allowed)
/// over the first reader's window [first, last] (first > last: an empty window).
ReaderLosses CompareReaders(const std::vector<FrameGap>& gaps, std::vector<std::uint64_t> recorded,
                            std::uint64_t first, std::uint64_t last);

}  // namespace aar::bench
