#pragma once
// A physics header that reaches up into the simulation layer: the layer check must reject it.
#include "core/sim/sim_io.hpp"
