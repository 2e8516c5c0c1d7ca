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

// The matrices / species / materials for all pairs: liggghts-luding, aspherix, liggghts-hysteresis
// (N × N matrices; hysteresis' k1 through per-type youngsModulus), mercurydpm (mixed species),
// yade, woo (one material per type, solved through the code's mixing rule, exports_mix.hpp).
// Throws std::invalid_argument naming the pair a code's rule cannot reproduce, for LAMMPS and
// the 3.0.4 dialect (one pair only), and for pairs whose dt or limitForce differ.
std::string export_pairs_text(const std::vector<PairExport>& pairs, int types);

}  // namespace luding::dem
