#pragma once
// Layout of the scaled ODE state (docs/integrator.md): overlap, rate, the plastic and viscous
// work integrals, and for oblique impacts the tangential velocity, spring and friction work.
namespace luding::integrate::detail {

enum Index : int { X = 0, V = 1, WP = 2, WV = 3, U = 4, XI = 5, WF = 6 };
constexpr int kHeadOnDim = 4;  // head-on scenes carry no tangential state at all
constexpr int kObliqueDim = 7;
constexpr int kMaxDim = 7;

}  // namespace luding::integrate::detail
