#pragma once
// JSON text for the files VertiSim++ and its plugins write: string literals and numbers that
// read back to the same double, independent of the locale.

#include <string>
#include <string_view>

#include "vertisim/sdk/abi.hpp"

namespace vertisim::sdk {

// A JSON string literal with quotes, backslashes and control characters escaped. Other bytes,
// UTF-8 included, are copied as they are.
VERTISIM_SDK_EXPORT void append_json_string(std::string& out, std::string_view value);
VERTISIM_SDK_EXPORT std::string json_string(std::string_view value);

// The shortest text that parses back to exactly `value` (std::to_chars); JSON has no NaN or
// infinity, so those become null.
VERTISIM_SDK_EXPORT void append_json_number(std::string& out, double value);
VERTISIM_SDK_EXPORT std::string json_number(double value);

}  // namespace vertisim::sdk
