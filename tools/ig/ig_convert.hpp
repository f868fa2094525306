#pragma once
/// \file
/// The DDS HoseModel and HoseState (idl/aar.idl) as the dependency-free types of the
/// image-generator header tools/ig/aar_hose_ig.h: what a Fast DDS IG such as aar_ig or the
/// recorder hands to aar_ig::Reconstruct. Field by field copies, no allocation, no exception.

#include "aar/idl/aar.h"
#include "tools/ig/aar_hose_ig.h"

namespace aar::tools {

/// The image-generator description of a HoseModel: revision, length [m], function counts (cut
/// to aar_ig::kMaxModes), samples s [m], reference shape [m] and frames [-] in A, basis [-].
void ToIgDescription(const ::aar::HoseModel& in, aar_ig::HoseDescription& out) noexcept;

/// The image-generator coefficients of a HoseState: model revision, c per direction [m], the
/// exit point p_WH [m] and the attitude q_WA of frame A (scalar first) [-].
void ToIgCoefficients(const ::aar::HoseState& in, aar_ig::HoseCoefficients& out) noexcept;

}  // namespace aar::tools
