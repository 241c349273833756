// Internal to src/solve: METHOD STIFF's exact Jacobian from the model's pattern and
// directional derivatives (docs/methods.md, "Jacobian"). The columns are coloured so that
// columns sharing no row are found by one directional derivative together (a chain's
// band needs three), and those the model does not differentiate are formed by grouped
// difference quotients. Values are kept in compressed sparse columns, the diagonal
// always present (CVODE forms I - gamma J in place).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "solve/solver.hpp"

namespace csmp::solve {

class JacobianBuilder {
 public:
  JacobianBuilder(const JacobianPattern& pattern, size_t n);

  size_t size() const { return n_; }
  size_t nonzeros() const { return rows_.size(); }
  double density() const;
  /// Colours of the exact columns: directional derivatives per evaluation.
  int32_t colours() const { return exact_colours_; }
  const std::vector<int64_t>& column_start() const { return start_; }
  const std::vector<int64_t>& row_index() const { return rows_; }
  const std::vector<double>& values() const { return values_; }
  /// What it does, for --stats: "3 directional derivatives (of 3 colours), 0 columns by
  /// difference quotients".
  std::string Describe() const;
  /// The pattern it was built from equals `pattern` (a rebound solver may keep it).
  bool Same(const JacobianPattern& pattern) const;

  /// The values at (t, y), with fy = ydot there; ewt (CSMP's error weights) and h size the
  /// difference-quotient increments. rhs_evals counts the model evaluations of those.
  /// False when an evaluation failed.
  bool Evaluate(OdeSystem& system, double t, const double* y, const double* fy, const double* ewt,
                double h, long& rhs_evals);

  /// --jacobian-check: the values just evaluated against central difference quotients
  /// of every column: the largest |J - C| / max(|J|, |C|, 1e-6 * the row's largest |C|,
  /// 1e-300) and where, into stats if larger than what it holds. False on a failed
  /// evaluation.
  bool Check(OdeSystem& system, double t, const double* y, const double* ewt, Stats& stats);

 private:
  /// Colours the columns with flag `dq` so that two columns of one colour share no row.
  std::vector<int32_t> Colour(uint8_t dq, int32_t& count) const;
  bool ExactColumns(OdeSystem& system, double t, const double* y);
  bool DqColumns(OdeSystem& system, double t, const double* y, const double* fy, const double* ewt,
                 double h, long& rhs_evals);
  /// Forward difference quotients of the columns `cols` (sharing no row) in one evaluation.
  bool Perturb(const std::vector<size_t>& cols, OdeSystem& system, double t, const double* y,
               const double* fy, const double* ewt, double h, long& rhs_evals);

  size_t n_;
  JacobianPattern pattern_;
  std::vector<int64_t> start_, rows_;
  std::vector<double> values_;
  std::vector<int32_t> colour_;  ///< per column, among its kind (exact or dq)
  int32_t exact_colours_ = 0, dq_colours_ = 0;
  size_t dq_columns_ = 0;
  std::vector<double> seeds_, out_, work_, fwork_, inc_;
};

/// --jacobian-check compares models up to this size (it holds two n x n matrices).
constexpr size_t kJacobianCheckMaxStates = 2000;

/// Lanes of one directional-derivative sweep: more colours take several sweeps.
constexpr size_t kJacobianLanes = 16;

}  // namespace csmp::solve
