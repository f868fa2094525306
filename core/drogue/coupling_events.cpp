#include "core/drogue/coupling_events.hpp"

namespace aar {

const char* DockingEventKindName(DockingEventKind kind) noexcept {
  switch (kind) {
    case DockingEventKind::kContact:
      return "contact";
    case DockingEventKind::kCapture:
      return "capture";
    case DockingEventKind::kDisconnect:
      return "disconnect";
    case DockingEventKind::kBreakaway:
      return "breakaway";
    case DockingEventKind::kHoseWhipWarning:
      return "hose_whip_warning";
  }
  return "contact";
}

bool DockingEventBuffer::Push(const DockingEvent& event) noexcept {
  if (count >= kMaxFrameEvents) {
    ++dropped;
    return false;
  }
  events[static_cast<std::size_t>(count)] = event;
  ++count;
  return true;
}

void DockingEventBuffer::Clear() noexcept {
  count = 0;
  dropped = 0;
}

}  // namespace aar
