#include "core/drogue/coupling_events.hpp"

namespace aar {

const char* CouplingEventKindName(CouplingEventKind kind) noexcept {
  switch (kind) {
    case CouplingEventKind::kContact:
      return "contact";
    case CouplingEventKind::kCapture:
      return "capture";
    case CouplingEventKind::kDisconnect:
      return "disconnect";
    case CouplingEventKind::kBreakaway:
      return "breakaway";
    case CouplingEventKind::kHoseWhipWarning:
      return "hose_whip_warning";
  }
  return "contact";
}

bool CouplingEventBuffer::Push(const CouplingEvent& event) noexcept {
  if (count >= kMaxFrameEvents) {
    ++dropped;
    return false;
  }
  events[static_cast<std::size_t>(count)] = event;
  ++count;
  return true;
}

void CouplingEventBuffer::Clear() noexcept {
  count = 0;
  dropped = 0;
}

}  // namespace aar
