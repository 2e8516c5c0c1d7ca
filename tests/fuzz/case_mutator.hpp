#pragma once
// Structured mutation of valid CASE.json / TARGET.json documents: mutating raw JSON text rarely produces an
// extreme but well-formed number in the right place, so bytes that are not JSON are read as a
// list of edits (which key, which value: 0, subnormals, 1 ± ε, 1e308, wrong types, removal)
// applied to one of a few valid templates. Deterministic in the bytes.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace luding::fuzz {

nlohmann::json mutated_case(const std::uint8_t* data, std::size_t size);
// The same for TARGET.json (free bounds, data, optimizer settings, the embedded case).
nlohmann::json mutated_target(const std::uint8_t* data, std::size_t size);

}  // namespace luding::fuzz
