// Whole-number command-line values read one way everywhere: decimal digits only. CLI11 reads
// integers with base auto-detection (a leading 0 is octal, 0x hex) and an empty value as 0;
// every integer option of every command goes through add_int_option instead.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace drape {

/// Reads `text` as a decimal whole number in [lo, hi]: an optional '-' then the digits 0-9 and
/// nothing else (no '+', space, base prefix, point or exponent; leading zeros are decimal, so
/// "010" is ten). Returns "" and sets `out`, or the reason it is not one (without the text).
std::string parse_decimal(const std::string& text, long long lo, long long hi, long long& out);

/// Adds the int option `name` read by parse_decimal over the whole int range: "--frames 0x10",
/// "--frames 1e3" and "--frames ''" are refused with one line naming the option. Range checks
/// stay with the caller (check() on the returned option, or the checks after parsing).
CLI::Option* add_int_option(CLI::App* cmd, const std::string& name, int& value, const std::string& description);

}  // namespace drape
