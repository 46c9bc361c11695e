#pragma once
// How the default policy shares the tolerance (docs/solver.md, "Error control"): half to the
// current's accumulated log error, 0.4 to each step's relative error of the power and of w^2 (so
// Q, a sum of non-negative increments, keeps that relative error), and a tenth to a negligible
// tail. The solver spends it (strand_solver.cpp); the trade's step bound predicts from it
// (solve_trade.cpp).
namespace glow {

inline constexpr double kLogShare = 0.4;
inline constexpr double kInvisibleLogShare = 0.1;
inline constexpr double kIncrementShare = 0.4;
inline constexpr double kTailShare = 0.1;

}  // namespace glow
