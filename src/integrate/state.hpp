#pragma once
// Layout of the scaled ODE state (docs/integrator.md): overlap, rate, the viscous work integral,
// and for oblique impacts the tangential velocity, spring and friction work. The plastic work is
// a closed form of δ on each branch (EventLoop::plastic_at), not a component.
namespace luding::integrate::detail {

enum Index : int { X = 0, V = 1, WV = 2, U = 3, XI = 4, WF = 5 };
constexpr int kHeadOnDim = 3;  // head-on scenes carry no tangential state at all
constexpr int kObliqueDim = 6;
constexpr int kMaxDim = 6;

}  // namespace luding::integrate::detail
