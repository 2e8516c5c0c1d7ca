#pragma once
// Typed, path-aware reads from nlohmann::json with the checks every key needs: type, finiteness,
// unknown keys with a "did you mean" hint.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "text.hpp"

namespace luding::io {

using nlohmann::json;

std::string join_path(const std::string& parent, const std::string& key);
std::string join_path(const std::string& parent, std::size_t index);

// JSON text → value with the input limits of io/limits.hpp: at most kMaxInputBytes, nesting at
// most kMaxDepth, at most kMaxValues values, and no key twice in one object (nlohmann would keep
// the last silently). `source` names the input in messages. Throws InputError.
json parse_json(const std::string& text, const std::string& source);
// The file's bytes, at most kMaxInputBytes (so /dev/zero or /dev/urandom end quickly), parsed.
json read_json_bounded(const std::string& file);
// A value built in memory (not by parse_json) nested deeper than kMaxDepth: InputError at `path`.
void check_depth(const json& value, const std::string& path);

// Throws InputError on any key of `object` not in `known`, with the closest known key as a hint.
void reject_unknown_keys(const json& object, const std::string& path, const std::vector<std::string>& known);
// The last check before a result is written: a NaN or infinity (nlohmann writes it as null) is an
// internal error naming its path (std::logic_error, exit 1), never a silent null in the output.
void check_finite(const json& result);
// The text of a result document: check_finite, then two-space indented JSON and a newline.
std::string result_text(const json& result);

const json& require_string(const json& parent, const std::string& key, const std::string& path);
const json& require_object(const json& parent, const std::string& key, const std::string& path);
void expect_object(const json& value, const std::string& path);

// A finite number (rejects strings such as "NaN", booleans, null, overflowed 1e999).
double as_number(const json& value, const std::string& path);
std::optional<double> optional_number(const json& object, const std::string& key, const std::string& path);
std::optional<std::string> optional_choice(const json& object, const std::string& key, const std::string& path,
                                           std::initializer_list<const char*> choices);
std::optional<bool> optional_switch(const json& object, const std::string& key,
                                    const std::string& path);  // "on"/"off" or true/false

std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace luding::io
