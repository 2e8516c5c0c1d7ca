#pragma once
// One colour per branch, shared by every plot.
#include <string>

#include "model/branch.hpp"

namespace luding::io {

inline std::string branch_style(model::Branch b) {
  switch (b) {
    case model::Branch::loading: return "lines lw 2.5 lc rgb '#1f77b4'";
    case model::Branch::unloading: return "lines lw 2.5 lc rgb '#2ca02c'";
    case model::Branch::adhesive: return "lines lw 2.5 lc rgb '#d62728'";
    case model::Branch::plastic_limit: return "lines lw 2.5 lc rgb '#9467bd'";
    case model::Branch::non_contact: return "lines lw 2.5 lc rgb '#ff7f0e'";
    case model::Branch::free: return "lines lw 2.5 lc rgb '#8c564b'";
    case model::Branch::separated: return "lines lw 1 lc rgb '#7f7f7f'";
  }
  return "lines";
}

}  // namespace luding::io
