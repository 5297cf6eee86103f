// The closed list of error codes: spec/numerics.md#errors.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace cgref {

// An error the spec defines. `code` is one of invalid_argument, out_of_range,
// degenerate, malformed; `detail` is the malformed sub-code (bad_magic, ...).
// The message (what()) is free text for humans and never compared.
class CgError : public std::runtime_error {
  public:
    CgError(std::string code, const std::string &message,
            std::optional<std::string> detail = std::nullopt)
        : std::runtime_error(message), code(std::move(code)), detail(std::move(detail)) {}

    std::string code;
    std::optional<std::string> detail;
};

inline CgError invalid(const std::string &message) {
    return CgError("invalid_argument", message);
}
inline CgError out_of_range(const std::string &message) {
    return CgError("out_of_range", message);
}
inline CgError degenerate(const std::string &message) {
    return CgError("degenerate", message);
}
inline CgError malformed(const std::string &detail, const std::string &message) {
    return CgError("malformed", message, detail);
}

}  // namespace cgref
