#pragma once
// One line per kind of warning (docs/fit.md "Warnings"): warnings that differ only in their
// numbers (the same check at seven velocities) are merged into one that lists the data.
#include <string>
#include <vector>

namespace luding::io {

// Groups `w` by the text with every number replaced by a placeholder (not within double quotes:
// `pair "1-2"` is a name), in order of first appearance. In a merged line the number that names
// the datum (after "v = " or "[", else the first that differs) lists every value ("at v = 0.05,
// 0.1, 0.2 m/s"), other numbers that differ give their range ("by 0.0324 to 0.0344"); numbers
// that agree are printed once.
std::vector<std::string> merge_warnings(const std::vector<std::string>& w);

}  // namespace luding::io
