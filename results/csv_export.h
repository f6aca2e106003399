// CSV export of a run's channels (issue 9, Build 4): wide "t,a,b,..." when every channel shares one time axis
// (always, for a complete run), long "channel,t,value" otherwise. Numbers are printed with 17 significant
// digits (%.17g), so they read back exactly.
//
// Thread safety: pure function.
#pragma once

#include <string>

#include "results/run_data.h"

namespace fsdyn::results {

std::string csv_text(const RunData& run);
std::string format_exact(double v);  // %.17g

}  // namespace fsdyn::results
