#include "taskgrasp/solver/newton.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace taskgrasp::solver {

NewtonSolver::NewtonSolver(const compiler::System& original, NewtonOptions options)
    : eval_(original), options_(options) {
  for (const auto& v : original.variables) {
    range_lo_.push_back(v.range.lo);
    range_hi_.push_back(v.range.hi);
  }
}

NewtonResult NewtonSolver::solve(std::vector<double> start, std::vector<double> lo, std::vector<double> hi) const {
  return run(std::move(start), std::move(lo), std::move(hi), options_.tolerance, options_.max_iterations,
             options_.initial_damping, false);
}

NewtonResult NewtonSolver::solve(const Box& box) const {
  const std::size_t nv = static_cast<std::size_t>(eval_.nv());
  if (box.size() < nv) throw std::invalid_argument("NewtonSolver: the box has fewer entries than the system has variables");
  std::vector<double> lo(nv), hi(nv), start(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    lo[i] = box.x[i].lo;
    hi[i] = box.x[i].hi;
    start[i] = 0.5 * (lo[i] + hi[i]);
  }
  return solve(std::move(start), std::move(lo), std::move(hi));
}

NewtonResult NewtonSolver::polish(std::vector<double> x, std::vector<double> lo, std::vector<double> hi) const {
  return run(std::move(x), std::move(lo), std::move(hi), 0.0, 30, 1e-9, true);
}

NewtonResult NewtonSolver::run(std::vector<double> x, std::vector<double> lo, std::vector<double> hi, double tolerance,
                               int max_iterations, double damping, bool polishing) const {
  const int nv = eval_.nv(), ne = eval_.ne();
  const auto unv = static_cast<std::size_t>(nv);
  if (lo.empty()) lo = range_lo_;
  if (hi.empty()) hi = range_hi_;
  if (x.size() != unv || lo.size() != unv || hi.size() != unv)
    throw std::invalid_argument("NewtonSolver: point or bounds do not match the system");
  for (std::size_t i = 0; i < unv; ++i) {
    if (!(lo[i] <= hi[i])) throw std::invalid_argument("NewtonSolver: empty bounds");
    x[i] = std::clamp(std::isfinite(x[i]) ? x[i] : 0.5 * (lo[i] + hi[i]), lo[i], hi[i]);
  }

  NewtonResult res;
  Eigen::VectorXd r, r_trial;
  eval_.residuals(x, r);
  ++res.evaluations;
  auto finish = [&](bool converged) {
    res.x = x;
    res.max_residual = r.size() ? r.cwiseAbs().maxCoeff() : 0.0;
    res.relative_residual = eval_.relative_residual(x);
    res.converged = converged;
    return res;
  };
  if (ne == 0) return finish(true);

  // Row equilibration, fixed for the run (the merit function must not change): rows of unit
  // gradient norm at the start, so millimetre-scale equations do not drown the unit-vector ones
  // in J J^T. The minimum-norm steps of W J dx = -W r are those of J dx = -r.
  Eigen::SparseMatrix<double> j = eval_.jacobian(x);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(ne);
  {
    Eigen::VectorXd norms = Eigen::VectorXd::Zero(ne);
    for (Eigen::Index k = 0; k < j.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(j, k); it; ++it) norms(it.row()) += it.value() * it.value();
    for (int e = 0; e < ne; ++e)
      if (norms(e) > 0.0) w(e) = 1.0 / std::sqrt(norms(e));
  }
  double f = (w.asDiagonal() * r).squaredNorm();
  double theta = damping;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::SparseMatrix<double> identity(ne, ne);
  identity.setIdentity();
  std::vector<double> trial(unv);
  double rel = eval_.relative_residual(x), best_rel = rel;
  int stagnant = 0;
  for (int it = 0; it < max_iterations; ++it) {
    if ((!polishing && rel <= tolerance) || f == 0.0) return finish(true);
    if (it > 0) j = eval_.jacobian(x);
    const Eigen::SparseMatrix<double> jw = w.asDiagonal() * j;
    const Eigen::VectorXd rw = w.asDiagonal() * r;
    ++res.iterations;
    const double f_before = f;
    bool accepted = false;
    // Retry with more damping on the same Jacobian until a step decreases ||W r||.
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      Eigen::VectorXd free = Eigen::VectorXd::Zero(nv);
      for (std::size_t i = 0; i < unv; ++i) free(static_cast<Eigen::Index>(i)) = lo[i] < hi[i] ? 1.0 : 0.0;
      Eigen::VectorXd dx = Eigen::VectorXd::Zero(nv);
      Eigen::VectorXd rhs = -rw;
      bool ok = true;
      constexpr int passes = 4;
      for (int pass = 0; pass < passes; ++pass) {
        const Eigen::SparseMatrix<double> jf = jw * free.asDiagonal();
        Eigen::SparseMatrix<double> a = jf * jf.transpose();
        const double lambda = std::max(theta * std::sqrt(f), 1e-14);
        a += lambda * identity;
        ldlt.compute(a);
        if (ldlt.info() != Eigen::Success) {
          ok = false;
          break;
        }
        const Eigen::VectorXd y = ldlt.solve(rhs);
        const Eigen::VectorXd step = jf.transpose() * y;
        // Variables the step moves out of their bounds go onto the bound, the rest is recomputed
        // (on the last pass the step is just projected).
        bool clamped = false;
        if (pass + 1 < passes) {
          for (std::size_t i = 0; i < unv; ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            if (free(k) == 0.0) continue;
            const double target = x[i] + dx(k) + step(k);
            if (target < lo[i] || target > hi[i]) {
              const double move = (target < lo[i] ? lo[i] : hi[i]) - x[i] - dx(k);
              dx(k) += move;
              rhs -= jw.col(k) * move;
              free(k) = 0.0;
              clamped = true;
            }
          }
        }
        if (!clamped) {
          dx += step;
          break;
        }
      }
      if (!ok || !dx.allFinite()) {
        theta *= 10.0;
        continue;
      }
      Eigen::VectorXd actual_dx(nv);
      for (std::size_t i = 0; i < unv; ++i) {
        trial[i] = std::clamp(x[i] + dx(static_cast<Eigen::Index>(i)), lo[i], hi[i]);
        actual_dx(static_cast<Eigen::Index>(i)) = trial[i] - x[i];
      }
      eval_.residuals(trial, r_trial);
      ++res.evaluations;
      const double f_trial = (w.asDiagonal() * r_trial).squaredNorm();
      const double predicted = f - (rw + jw * actual_dx).squaredNorm();
      const double actual = f - f_trial;
      if (std::isfinite(f_trial) && actual > 0.0) {
        const double rho = predicted > 0.0 ? actual / predicted : 0.0;
        x = trial;
        r = r_trial;
        f = f_trial;
        accepted = true;
        if (rho > 0.75) theta = std::max(theta / 4.0, 1e-12);
        else if (rho < 0.25) theta *= 4.0;
      } else {
        theta *= 10.0;
        if (polishing && attempt >= 2) break;
      }
    }
    if (!accepted) break;
    // Stop at the floating-point floor (the relative residual no longer halves once it is
    // small), or when the merit function has stopped moving altogether.
    rel = eval_.relative_residual(x);
    const bool progress = rel < 0.5 * best_rel || (rel > 1e-8 && f < (1.0 - 1e-9) * f_before);
    if (progress) stagnant = 0;
    else if (++stagnant >= 3) break;
    best_rel = std::min(best_rel, rel);
  }
  return finish(rel <= std::max(tolerance, polishing ? 1e-12 : 0.0));
}

NewtonResult solve_newton(const compiler::System& original, std::vector<double> start, std::vector<double> lo,
                          std::vector<double> hi, NewtonOptions options) {
  return NewtonSolver(original, options).solve(std::move(start), std::move(lo), std::move(hi));
}

NewtonResult polish(const compiler::System& original, std::vector<double> point, std::vector<double> lo,
                    std::vector<double> hi) {
  return NewtonSolver(original).polish(std::move(point), std::move(lo), std::move(hi));
}

}  // namespace taskgrasp::solver
