#pragma once
// Every tuning knob of the solver, with its default, in one place.
namespace isac::conic {

struct Settings {
  double eps_abs = 1e-6;     // absolute tolerance on residuals and gap (inf-norms)
  double eps_rel = 1e-6;     // relative tolerance, scaled by the data and iterate norms
  double eps_infeas = 1e-7;  // certificate tolerance for infeasibility / unboundedness
  int max_iters = 100000;
  double time_limit_s = 0.0;   // wall-clock limit of one solve; 0 means none
  double alpha = 1.5;          // Douglas-Rachford relaxation, in (0, 2)
  double rho_x = 1e-6;         // metric weight of x
  double scale = 3.0;          // initial dual scale: the metric weight of y is 1/scale
  bool adaptive_scale = true;  // rebalance primal and dual progress by refactoring
  bool normalize = true;       // Ruiz equilibration of A, b, c
  int normalize_passes = 15;
  int acceleration_memory = 30;  // Anderson memory; 0 turns acceleration off
  int acceleration_type = 2;     // 1: type-I (secant), 2: type-II (least squares)
  double acceleration_regularization = 1e-10;
  double acceleration_safeguard = 1.0;  // reject a step whose residual grows by more
  int check_interval = 1;               // iterations between termination checks
  // Newton refinement of the residual map (refinement.hpp): at most
  // refine_steps steps per attempt, 0 turns it off; an attempt stops when
  // three steps in a row fail to cut the best residual by the factor
  // refine_gain (the line search is nonmonotone). Attempts: at
  // the start of a warm solve; in a cold one once the iterate is within
  // refine_trigger times the tolerances, then again whenever it has come ten
  // times closer or run twice as many iterations; and at an iteration limit.
  // Only for cones whose blocks (second-order, PSD) have at most
  // refine_max_block_rows rows.
  int refine_steps = 30;
  int refine_max_block_rows = 64;
  double refine_trigger = 1e6;
  double refine_gain = 0.99;
  bool warm_start = false;  // start from the previous solve (or the given point)
  bool verbose = false;

  // Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;
};

}  // namespace isac::conic
