#pragma once
// Shortest round-trip decimal text of a double (std::to_chars), in the two layouts ludingcal
// writes: JSON as nlohmann_json prints it (so a streamed result is byte-for-byte the DOM's dump),
// and CSV as plain shortest text.
#include <cstddef>
#include <string>

namespace luding::io {

// Room a number may be written into: "-1.2345678901234567e-308" is 24 characters, and the writers
// copy digits in fixed 17-byte pieces that may run up to 34 bytes past the start.
inline constexpr std::size_t kNumberChars = 48;

// nlohmann's layout: fixed point for 1e-5 <= |x| < 1e15 with at least one decimal ("1000.0",
// "0.001"), otherwise d.ddde±XX ("6.25e-05", "1e+300"); non-finite numbers as null. Returns the end.
char* json_number(char* out, double x);

// std::to_chars' shortest form ("1000", "6.25e-05"); nan and inf as "nan", "inf", "-inf".
char* csv_number(char* out, double x);

// Decimal integer.
char* integer_text(char* out, long x);

// For messages: the shortest text that reads back as x ("0.1", "-0", "1e+300", "nan", "inf"; never
// "-nan", never std::to_string's "-0.000000" or its 300-digit integers).
std::string number_text(double x);
// A count or estimate for messages, three significant digits: "4096", "1.57e+06", "4.1e+10".
std::string short_number(double x);

}  // namespace luding::io
