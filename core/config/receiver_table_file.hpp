#pragma once
/// \file
/// The receiver flow-field table file (docs/flow_table_format.md): reading, validating and
/// writing format version 1. The table itself (interpolation) is core/flow/receiver_table.hpp.
/// Not real-time safe.

#include <iosfwd>
#include <string>

#include "core/flow/receiver_table.hpp"

namespace aar {

/// Current version of the table format (docs/flow_table_format.md).
inline constexpr int kFlowTableFormatVersion = 1;

/// Parses a table given as text; `origin` names it in messages ("file:line: field: problem").
/// Throws InputError on a truncated, malformed, non-finite or inconsistent table, or on an
/// increment beyond IncrementBound (naming its line, case and node). Not real-time
/// safe.
ReceiverFlowTable ParseReceiverFlowTable(const std::string& text, const std::string& origin);

/// Loads a table file. Throws InputError (unreadable file, or as ParseReceiverFlowTable).
/// Not real-time safe.
ReceiverFlowTable LoadReceiverFlowTable(const std::string& path);

/// Writes `data` in format version 1; velocities with `decimals` digits after the point [m/s].
void WriteReceiverFlowTable(const ReceiverFlowTableData& data, std::ostream& out, int decimals = 3);

}  // namespace aar
