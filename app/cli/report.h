// The report's text form for `drape run` without --json. The report itself (run_frames,
// make_report, run_report) is drape/report.h, shared with the Python module.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "drape/report.h"

namespace drape {

/// "1 thread", "2 threads": `n` and the noun, plural unless n is 1.
std::string counted(long long n, const std::string& noun);

/// A short human-readable version of the report (with the contact line when it has one).
std::string format_report(const nlohmann::json& r);

}  // namespace drape
