#pragma once
// The properties the fuzz targets check. Shared by the libFuzzer entry points (clang,
// -fsanitize=fuzzer) and by fuzz_replay (any compiler), which runs the seed corpus and every
// input in tests/fuzz/regressions/ as ordinary ctest cases. A violated property aborts with a
// message on stderr (a crash is what libFuzzer records).
#include <cstddef>
#include <cstdint>
#include <string>

namespace luding::fuzz {

// Prints "fuzz check failed [target]: what" to stderr and aborts.
[[noreturn]] void fail(const char* target, const std::string& what);

// CASE.json bytes → json::parse → io::parse_case under several Needs: either a case whose law
// satisfies the validated invariants (then a short quasi-static curve with finite vertices), or
// io::InputError. Any other exception is a bug. Bytes that are not JSON are read as structured
// edits of a valid case (case_mutator.hpp).
void check_case_input(const std::uint8_t* data, std::size_t size);

// Bytes → law parameters in their valid ranges + an overlap sequence → model::hysteretic_force
// along it: finite force and history, branch consistent with the force and the switching table,
// the bounds of eq. (5), continuity of the curve.
void check_law_input(const std::uint8_t* data, std::size_t size);

// TARGET.json bytes → json::parse → io::parse_target: a well-posed fit problem (bounds inside
// each symbol's domain, finite data, a valid embedded case) or io::InputError.
void check_target_input(const std::uint8_t* data, std::size_t size);

// Dispatch by target name ("case", "law", "target"); false for an unknown name.
bool check_input(const std::string& target, const std::uint8_t* data, std::size_t size);

}  // namespace luding::fuzz
