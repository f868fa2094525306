#pragma once
/// \file
/// The check aar_flowgen applies to a computed table before writing it: every increment within
/// IncrementBound (core/flow/receiver_table.hpp), so that a singularity of the model can never
/// ship. Not real-time safe.

#include <string>

#include "core/config/receiver_table_file.hpp"
#include "core/flow/receiver_table.hpp"

namespace aar::flowgen {

/// Throws std::runtime_error (exit code 1: the computation failed, not the input) "out_path:
/// not written: case ..., node ...: |increment| ... exceeds ..." if an increment of `data` is
/// beyond IncrementBound.
void CheckBeforeWriting(const ReceiverFlowTableData& data, const std::string& out_path);

}  // namespace aar::flowgen
