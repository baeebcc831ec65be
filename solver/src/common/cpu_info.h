// Host CPU description for reports.
#pragma once

#include <string>

namespace drape {

/// The CPU's model name from /proc/cpuinfo, or "CPU".
std::string cpu_model_name();

}  // namespace drape
