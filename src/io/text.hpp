#pragma once
// Text for messages: every byte of a key, a value or a file name that reaches the terminal is
// printable, valid UTF-8, and cut only between characters (issue 12: a key holding \u0000
// truncated the message; messages were cut inside a UTF-8 character).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace luding::io {

// `s` with control characters escaped (\n, \t, \u0000, ...), bytes that are not UTF-8 shown as
// \xNN, and cut to at most `max_bytes` on a character boundary ("..." marks a cut).
std::string printable(const std::string& s, std::size_t max_bytes = 4096);

// Compact JSON text of a value for a message, at most `max_bytes`: written piece by piece and
// stopped at the budget, so a huge or deeply nested value costs O(max_bytes), never a full dump.
std::string show(const nlohmann::json& value, std::size_t max_bytes = 60);

// Length of the UTF-8 sequence starting at s[i] (1..4), or 0 if it is not valid UTF-8 there.
std::size_t utf8_length(const std::string& s, std::size_t i);

}  // namespace luding::io
