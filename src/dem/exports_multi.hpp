#pragma once
// Several pairs in one input (issue 20 item 2, docs/dialects.md "Several materials"): N atom types,
// each pair (i, j) of types with its own fitted law. Pure text, as exports.hpp.
#include <string>
#include <vector>

#include "exports.hpp"

namespace luding::dem {

struct PairExport {
  std::string name;
  int i = 1, j = 1;  // 1-based atom types; j is the wall type when in.wall
  ExportInput in;    // the pair's export input (its own m*, R*, e, dt)
};

// The matrices / species for all pairs. Throws std::invalid_argument naming the reason for a
// target that cannot hold per-pair values (Yade, Woo: mixing rules; hooke/hysteresis: k1 from a
// per-type Young's modulus; Aspherix, LAMMPS), and for pairs whose dt or limitForce differ.
std::string export_pairs_text(const std::vector<PairExport>& pairs, int types);

}  // namespace luding::dem
