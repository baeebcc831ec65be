#include "cli/int_option.h"

#include <charconv>
#include <limits>
#include <system_error>

namespace drape {

std::string parse_decimal(const std::string& text, long long lo, long long hi, long long& out) {
    if (text.empty()) return "empty, expected a decimal whole number";
    const size_t digits_from = text[0] == '-' ? 1 : 0;
    if (digits_from == text.size()) return "not a decimal whole number";
    for (size_t i = digits_from; i < text.size(); ++i)
        if (text[i] < '0' || text[i] > '9') return "not a decimal whole number (digits 0-9 only)";
    long long v = 0;
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
    if (err == std::errc::result_out_of_range || v < lo || v > hi)
        return "out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")";
    if (err != std::errc() || end != text.data() + text.size()) return "not a decimal whole number";
    out = v;
    return "";
}

CLI::Option* add_int_option(CLI::App* cmd, const std::string& name, int& value, const std::string& description) {
    // A transform, so it runs before any check() and before CLI11's own conversion, which then
    // sees the canonical decimal text (no leading zeros left to be read as octal).
    const CLI::Validator decimal(
        [](std::string& v) {
            long long n = 0;
            const std::string why =
                parse_decimal(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), n);
            // Raw, cut short: main makes every CLI11 message printable (escaping it here too
            // would escape the escapes).
            if (!why.empty())
                return v.empty() ? why : "'" + v.substr(0, 32) + (v.size() > 32 ? "...' is " : "' is ") + why;
            v = std::to_string(n);
            return std::string();
        },
        "", "DECIMAL");
    return cmd->add_option(name, value, description)->transform(decimal)->capture_default_str();
}

}  // namespace drape
