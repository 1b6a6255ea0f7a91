// `milp`: the paper's MIQCP [C20 eq (2)] with the quadratic connectivity constraint linearised,
// solved by GLPK's branch and cut (glp_intopt).
//
// clang-format off
//   min  Σ_k Σ_j ‖r_ac,k − r_dj‖ δ_jk                                      (2a)
//   s.t. Σ_k δ_jk = 1                      for every defender j            (2b)
//        Σ_j δ_jk = n_k                    for every swarm k               (2c)
//        Σ_{j<N} z_jk ≥ n_k − 1            for every swarm k               (2d), with z_jk = δ_jk δ_(j+1)k
//        Σ_k Σ_j δ_jk = N_d                                                (2e) (implied by (2b))
//        z_jk ≤ δ_jk,  z_jk ≤ δ_(j+1)k,  0 ≤ z_jk ≤ 1,  δ_jk ∈ {0, 1}       (2f) and the linearisation
// clang-format on
// For binary δ the largest feasible z_jk is min(δ_jk, δ_(j+1)k) = δ_jk δ_(j+1)k, so (2d) holds for
// some z exactly when it holds for the products: the linearisation keeps the feasible set, and z
// need not be integer. With |run| = n_k fixed, n_k − 1 adjacent pairs force one contiguous run.
#include <glpk.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "c2gap_solvers.hpp"
#include "stringnet/model/names.hpp"

namespace stringnet::c2gap {
namespace {

// Columns: δ_jk = 1 + j K + k, then z_jk = 1 + N K + j K + k (j < N − 1).
struct Columns {
  int n = 0, k_count = 0;
  int delta(int j, int k) const { return 1 + j * k_count + k; }
  int z(int j, int k) const { return 1 + n * k_count + j * k_count + k; }
};

// The linearised model (2a)-(2f) as a GLPK problem (the caller deletes it).
glp_prob* build_model(const AssignmentProblem& problem, const RunCosts& costs, const Columns& c) {
  const int n = c.n, k_count = c.k_count;
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int num_z = (n - 1) * k_count;
  glp_add_cols(lp, n * k_count + num_z);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < k_count; ++k) {
      glp_set_col_kind(lp, c.delta(j, k), GLP_BV);
      glp_set_obj_coef(lp, c.delta(j, k), costs.distance(k, j));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int k = 0; k < k_count; ++k) glp_set_col_bnds(lp, c.z(j, k), GLP_DB, 0.0, 1.0);

  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto entry = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  auto add_row = [&](int type, double lo, double up) {
    const int row = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, row, type, lo, up);
    return row;
  };
  for (int j = 0; j < n; ++j) {  // (2b)
    const int row = add_row(GLP_FX, 1.0, 1.0);
    for (int k = 0; k < k_count; ++k) entry(row, c.delta(j, k), 1.0);
  }
  for (int k = 0; k < k_count; ++k) {  // (2c)
    const double nk = problem.swarms[static_cast<std::size_t>(k)].size;
    const int row = add_row(GLP_FX, nk, nk);
    for (int j = 0; j < n; ++j) entry(row, c.delta(j, k), 1.0);
  }
  for (int k = 0; k < k_count; ++k) {  // (2d), linearised
    const double nk = problem.swarms[static_cast<std::size_t>(k)].size;
    const int row = add_row(GLP_LO, nk - 1.0, 0.0);
    for (int j = 0; j + 1 < n; ++j) entry(row, c.z(j, k), 1.0);
  }
  {  // (2e)
    const int row = add_row(GLP_FX, n, n);
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < k_count; ++k) entry(row, c.delta(j, k), 1.0);
  }
  for (int j = 0; j + 1 < n; ++j)
    for (int k = 0; k < k_count; ++k) {  // z_jk ≤ δ_jk, z_jk ≤ δ_(j+1)k
      const int r1 = add_row(GLP_UP, 0.0, 0.0);
      entry(r1, c.z(j, k), 1.0);
      entry(r1, c.delta(j, k), -1.0);
      const int r2 = add_row(GLP_UP, 0.0, 0.0);
      entry(r2, c.z(j, k), 1.0);
      entry(r2, c.delta(j + 1, k), -1.0);
    }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return lp;
}

// The status of glp_intopt's return `ret` and MIP status `mip`, and its message.
void set_status(int ret, int mip, bool have_solution, AssignmentSolver::Outcome& out) {
  if (ret == 0 && mip == GLP_OPT) {
    out.status = SolveStatus::optimal;
  } else if (have_solution) {
    out.status = SolveStatus::feasible;
    out.message = "GLPK time limit: best integer solution so far (not proven optimal)";
  } else if (ret == GLP_ETMLIM) {
    out.status = SolveStatus::time_limit;
    out.message = "GLPK time limit before any integer solution";
  } else if (ret == GLP_ENOPFS || mip == GLP_NOFEAS) {
    out.status = SolveStatus::infeasible;
    out.message = "GLPK: no feasible assignment";
  } else {
    out.status = SolveStatus::error;
    out.message = "GLPK glp_intopt returned " + std::to_string(ret);
  }
}

class MilpSolver final : public AssignmentSolver {
 public:
  const char* name() const override { return name_of(AssignmentSolverKind::milp); }

  Outcome solve(const AssignmentProblem& problem, Budget budget) override {
    const auto t0 = Clock::now();
    Outcome out;
    if (auto bad = reject_malformed(problem, t0)) return *bad;
    const Columns c{static_cast<int>(problem.defenders.size()),
                    static_cast<int>(problem.swarms.size())};
    if (c.k_count == 0) {
      out.status = SolveStatus::optimal;
      out.result.solve_ms = ms_since(t0);
      return out;
    }
    const RunCosts costs(problem);
    glp_term_out(GLP_OFF);
    glp_prob* lp = build_model(problem, costs, c);

    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.presolve = GLP_ON;
    parm.msg_lev = GLP_MSG_OFF;
    const double limit_ms = std::clamp(budget.seconds * 1000.0, 1.0, static_cast<double>(INT_MAX));
    parm.tm_lim = static_cast<int>(limit_ms);
    const int ret = glp_intopt(lp, &parm);
    const int mip = glp_mip_status(lp);

    const bool have_solution =
        (ret == 0 || ret == GLP_ETMLIM) && (mip == GLP_OPT || mip == GLP_FEAS);
    if (have_solution) {  // each defender's swarm: its largest δ_jk
      out.result.swarm_of_defender.assign(static_cast<std::size_t>(c.n), 0);
      for (int j = 0; j < c.n; ++j) {
        int best = 0;
        for (int k = 1; k < c.k_count; ++k)
          if (glp_mip_col_val(lp, c.delta(j, k)) > glp_mip_col_val(lp, c.delta(j, best))) best = k;
        out.result.swarm_of_defender[static_cast<std::size_t>(j)] = best;
      }
      out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
    }
    set_status(ret, mip, have_solution, out);
    if (have_solution && !is_feasible(problem, out.result.swarm_of_defender)) {
      out.status = SolveStatus::error;
      out.message = "GLPK returned an assignment that breaks the run constraints";
    }
    glp_delete_prob(lp);
    out.result.solve_ms = ms_since(t0);
    return out;
  }
};

}  // namespace

std::unique_ptr<AssignmentSolver> make_milp_solver() { return std::make_unique<MilpSolver>(); }

}  // namespace stringnet::c2gap
