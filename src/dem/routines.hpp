#pragma once
// The per-code force routines behind dem::contact_force (one function per code, as read in its
// source; file:line in each definition and in docs/dialects.md). Inline, in liggghts.hpp and
// others.hpp, so that the replay's step loop (replay.cpp) compiles each code's routine into it.
#include "liggghts.hpp"
#include "others.hpp"

namespace luding::dem {

// The code's routine, picked at compile time (the replay's step loop compiles it in).
template <Code C>
Force routine(const Params& p, const State& s, double delta, double delta_dot) {
  if constexpr (C == Code::mercurydpm)
    return detail::mercury(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_luding)
    return detail::liggghts_luding(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_hysteresis)
    return detail::liggghts_hysteresis(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_hysteresis_304)
    return detail::liggghts_304(p, s, delta, delta_dot);
  else if constexpr (C == Code::aspherix)
    return detail::aspherix(p, s, delta, delta_dot);
  else if constexpr (C == Code::yade)
    return detail::yade(p, s, delta, delta_dot);
  else
    return detail::woo(p, s, delta, delta_dot);
}

// The one switch on the code per replay: F<code>::run(a...).
template <template <Code> class F, class... A>
auto dispatch(Code c, A&&... a) {
  switch (c) {
    case Code::mercurydpm: return F<Code::mercurydpm>::run(a...);
    case Code::liggghts_luding: return F<Code::liggghts_luding>::run(a...);
    case Code::liggghts_hysteresis: return F<Code::liggghts_hysteresis>::run(a...);
    case Code::liggghts_hysteresis_304: return F<Code::liggghts_hysteresis_304>::run(a...);
    case Code::aspherix: return F<Code::aspherix>::run(a...);
    case Code::yade: return F<Code::yade>::run(a...);
    case Code::woo: break;
  }
  return F<Code::woo>::run(a...);
}

}  // namespace luding::dem
