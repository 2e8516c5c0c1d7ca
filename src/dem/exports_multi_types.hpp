#pragma once
// Several pairs for the codes with per-material parameters or peratomtypepair matrices other than
// `model luding` (exports_multi_types.cpp). Throw std::invalid_argument naming the pair a code's
// mixing rule cannot reproduce (exports_mix.hpp).
#include <string>
#include <vector>

#include "exports_multi.hpp"

namespace luding::dem {

std::string yade_pairs(const std::vector<PairExport>& pairs, int n, double dt);
std::string woo_pairs(const std::vector<PairExport>& pairs, int n, double dt);
std::string hysteresis_pairs(const std::vector<PairExport>& pairs, int n, double dt);
std::string aspherix_pairs(const std::vector<PairExport>& pairs, int n, double dt);

// One `fix ID all property/global NAME peratomtypepair N` row-major symmetric matrix (exports_multi.cpp).
std::string pair_matrix(const std::string& id, const std::string& name, int n, const std::vector<PairExport>& pairs,
                        double (*value)(const ExportInput&));

}  // namespace luding::dem
