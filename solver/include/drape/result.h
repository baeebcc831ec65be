// A value or an error message: what factories and loaders return instead of throwing.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace drape {

/// Holds either a T or a human-readable error message (never both).
template <class T>
class Result {
public:
    /// Success.
    Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
    /// Failure with a message.
    static Result failure(std::string message) { Result r; r.error_ = std::move(message); return r; }
    /// True when a value is held.
    bool ok() const { return value_.has_value(); }
    /// True when a value is held.
    explicit operator bool() const { return ok(); }
    /// The value (only when ok()).
    T& value() { return *value_; }
    /// The value (only when ok()).
    const T& value() const { return *value_; }
    /// Moves the value out (only when ok()).
    T take() { return std::move(*value_); }
    /// The error message (empty when ok()).
    const std::string& error() const { return error_; }

private:
    Result() = default;
    std::optional<T> value_;
    std::string error_;
};

/// Result without a value: ok or an error message.
struct Status {
    std::string error;  ///< empty on success
    /// True on success.
    bool ok() const { return error.empty(); }
    /// Success.
    static Status success() { return {}; }
    /// Failure with a message.
    static Status failure(std::string m) { return {std::move(m)}; }
};

/// "a, b or c": the choices an error message offers.
inline std::string choice_list(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return out;
}

}  // namespace drape
