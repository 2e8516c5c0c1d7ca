// The CSVs io/results.cpp and io/dem_results.cpp build in one piece (collide --csv, the dem
// sweep) write every number as its shortest round-trip text (std::to_chars), as the streamed
// sweep and curve CSVs do: each cell reads back to the very double of the result.
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "engine/collide.hpp"
#include "io/results.hpp"
#include "section5.hpp"

using namespace luding;

namespace {
std::string shortest(double x) {
  char b[64];
  return {b, std::to_chars(b, b + sizeof b, x).ptr};
}

std::vector<std::vector<std::string>> cells(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

// The numeric cells of a trajectory row, in the column order of io/columns.hpp.
std::vector<double> numbers(const model::CollisionResult& r, std::size_t i) {
  const model::Sample& x = r.trajectory[i];
  std::vector<double> v{x.t, x.overlap, x.rate, x.force};
  if (!r.tangential_trajectory.empty()) {
    const model::TangentialSample& u = r.tangential_trajectory[i];
    v.insert(v.end(), {u.displacement, u.velocity, u.force});
  }
  return v;
}

void check_shortest(const model::CollisionResult& r) {
  const auto rows = cells(io::trajectory_csv(r));
  REQUIRE(rows.size() == r.trajectory.size() + 1);
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const std::vector<double> v = numbers(r, i);
    const auto& row = rows[i + 1];
    REQUIRE(row.size() == v.size() + 1);  // + branch after the fourth number
    CHECK(row[4] == model::branch_name(r.trajectory[i].branch));
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::string& cell = row[k < 4 ? k : k + 1];
      CAPTURE(i, k, cell);
      CHECK(cell == shortest(v[k]));
      CHECK(std::strtod(cell.c_str(), nullptr) == v[k]);
    }
  }
}
}  // namespace

TEST_CASE("trajectory_csv: shortest round-trip numbers, head-on and oblique", "[io][results][csv]") {
  model::CollisionResult r;
  // Values whose %.17g text is longer than the shortest one, and the ends of the range.
  r.trajectory = {{0.0, 0.1, -1.0 / 3.0, 1e-300, model::Branch::loading},
                  {5e-324, 123456.789, 2.5e17, -0.0, model::Branch::unloading},
                  {1.7976931348623157e308, 6.25e-05, 1e15, 0.3, model::Branch::adhesive}};
  const auto head_on = cells(io::trajectory_csv(r));
  CHECK(head_on[0] == std::vector<std::string>{"t [s]", "overlap [m]", "rate [m/s]", "force [N]", "branch"});
  CHECK(head_on[1] == std::vector<std::string>{"0", "0.1", "-0.3333333333333333", "1e-300", "loading"});
  CHECK(head_on[2] == std::vector<std::string>{"5e-324", "123456.789", "2.5e+17", "-0", "unloading"});
  check_shortest(r);
  r.tangential_trajectory = {{0.2, -0.7, 1e-9}, {0.0, 2.0 / 3.0, 4.5}, {1e-20, 7.0, -0.1}};
  const auto oblique = cells(io::trajectory_csv(r));
  CHECK(oblique[0].size() == 8);
  CHECK(oblique[2][5] == "0");
  CHECK(oblique[2][6] == "0.6666666666666666");
  check_shortest(r);
}

TEST_CASE("trajectory_csv of a real collision: every cell is the sample's shortest text", "[io][results][csv]") {
  engine::SolverConfig cfg;
  cfg.record_trajectory = true;
  for (const char* method : {"exact", "rk8pd", "verlet"}) {
    cfg.method = *engine::method_by_name(method);
    const model::CollisionResult r = engine::collide(testing::table(), testing::scene(0.2), cfg);
    CAPTURE(method);
    REQUIRE(r.trajectory.size() > 10);
    check_shortest(r);
  }
}
