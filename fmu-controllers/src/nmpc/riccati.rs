//! A QP solver for the optimal control problem's stage structure: a primal-dual interior-point
//! method (Mehrotra predictor-corrector) whose Newton step is a Riccati recursion over the
//! stages, as HPIPM does (Frison and Diehl, 2020; Rao, Wright and Rawlings, 1998; Domahidi et
//! al., 2012). The work per iteration is `O(N (nx³ + nx² nu))` with fixed-size kernels for our
//! sizes (nx = 12 or 13, nu = 4), where a general sparse solver factorises the whole KKT matrix.
//! Nothing is allocated after [`Riccati::new`].
//!
//! **The problem** (the same as [`super::ocp`]'s, stage by stage):
//!
//! ```text
//! min  sum_j 1/2 x_j' Q_j x_j + qx_j' x_j + 1/2 u_j' R u_j + qu_j' u_j + sum_k (l1_k e_jk + l2_k e_jk²)
//! s.t. x_0 = x0,   x_(j+1) = A_j x_j + B_j u_j + c_j                     (j < N)
//!      lo_i <= g_i' u_j <= hi_i                                           (hard input rows, j < N)
//!      lo_jk - e_jk <= c_jk' x_j <= hi_jk + e_jk,   e_jk >= 0             (soft rows, j >= 1)
//! ```
//!
//! with `Q_j = Q` for `j < N` and `Q_N` at the end, `R` diagonal.
//!
//! **Iteration.** Every inequality is `v_i(w) >= 0` with a slack `s_i > 0` (`v_i(w) = s_i` at
//! the solution) and a multiplier `lambda_i > 0`; `Sigma = diag(lambda / s)`. With a target
//! complementarity `t_i` (`sigma mu` in the corrector, minus Mehrotra's second-order term),
//! the Newton direction minimises
//!
//! ```text
//! 1/2 dw' (H + G' Sigma G) dw + (grad f(w) - G' b)' dw,   b_i = t_i / s_i - Sigma_i (v_i(w) - s_i),
//! ```
//!
//! subject to the linearised dynamics (`dx_0 = 0`, `dx_(j+1) = A_j dx_j + B_j du_j`; the start is
//! dynamically feasible, so every iterate stays so). Each soft row's slack enters only its own
//! three inequalities, so `de` is eliminated within its stage (a rank-one term on `x_j`'s
//! Hessian); the input rows add to `u_j`'s. The remaining equality-constrained LQ problem is
//! solved by the backward recursion
//!
//! ```text
//! Rb = R~ + B'PB,  Sb = B'PA,  K = -Rb^-1 Sb,  k = -Rb^-1 (r~ + B'p),
//! P <- Q~ + A'PA + Sb'K,  p <- q~ + A'p + Sb'k,
//! ```
//!
//! and the forward pass `du_j = K_j dx_j + k_j`. The factorisation (`Rb`'s Cholesky factor and
//! `K`) serves both the predictor and the corrector: only `p, k` are recomputed.
//!
//! **Start.** From the linearisation point's inputs (in real-time iteration the previous
//! solution shifted, which the FMU state holds), centred on a small complementarity `mu0`
//! (1e-4 by default; each controller sets its own, its `WARM_MU0`). When one of its first two
//! predictor steps is shorter than `restart_step` the start was too far from the central path
//! (a transient, a new reference, a row becoming active): the iteration starts again from the
//! same inputs centred on `mu0_retry` (1e-1), and after a short first step from there from the
//! cold start (slacks and multipliers of order one); each start it dropped counts as an
//! iteration. The second step is checked too because a row that becomes active can let the
//! first one through and stop the next. A warm start whose complementarity is already above
//! `restart_mu` (10) times `mu0` is dropped for the second one before its first iteration: a
//! soft row the shifted plan violates starts with its multiplier near the penalty, and such a
//! start's predictor step is short almost always. The warm start also takes the multipliers of
//! the plan's QP ([`Riccati::set_prior`]; the plan keeps them and shifts them with itself): a
//! side that was active starts at `max(v, mu0 / lambda_prior)` with the multiplier `mu0 / s`,
//! i.e. near its old multiplier, and a soft row's violated side likewise. Nothing else of an
//! earlier solve is kept in the solver, and the plan with its multipliers is the FMU state, so
//! a restored FMU state solves alike, bit for bit.
//!
//! **Step.** The corrector's step keeps every slack and multiplier at least 1% of its value
//! (fraction to the boundary 0.99), and its target complementarity `sigma mu` is at least a
//! tenth of the tolerance (further down the barrier terms dwarf the rest and the dual residual
//! stalls). A longer trial step, to the fraction `1 - 1e-8`, is kept when it ends the solve,
//! else the iteration goes on from the 0.99 step (the point before the trial is restored
//! exactly): near the solution the inactive multipliers then reach zero in one step instead
//! of a hundredth per step, and a steady QP ends after one iteration from the warm start.
//!
//! What each of these rules buys, measured, and what was tried instead: docs/PERFORMANCE.md,
//! "The QP solver's rules".
//!
//! **Ending.** Solved when the primal residual `max |v(w) - s|` and the dual residual (the
//! inputs' stationarity with the costates of the dynamics) are below `tol` (relative to the
//! bounds' and the linear cost's size) and the complementarity `mu = s'lambda / m` below
//! `mu_ratio tol` (see [`Settings::mu_ratio`]); almost solved below `tol_inaccurate`
//! when the iterations or the optional time budget ([`Settings::time_limit`]) run out;
//! otherwise the iteration limit, the time budget, an infeasible problem (hard rows
//! with `lo > hi`, or the primal residual stuck while the rest converged), or a numerical error
//! (a non-positive pivot, a non-finite value). The hard rows' consistency `lo <= hi` is exact
//! feasibility for the row families the controllers use (the rotor set, whose rows are the
//! invertible allocation, and the box).

use nalgebra::{Matrix4, SMatrix, SVector, Vector4};

use super::kernels::{mul, mul_sparse, Pattern};

pub const NU: usize = 4;

/// The corrector's target complementarity is at least this fraction of the complementarity's
/// tolerance.
const TARGET_FLOOR: f64 = 0.1;

/// The trial step's fraction to the boundary: every slack and multiplier stays positive, and
/// the primal and dual residuals, linear in the step, shrink by nearly the full step.
const TRIAL_FRACTION: f64 = 1.0 - 1e-8;

/// The smallest complementarity tolerance `mu_ratio` makes (unless `tol` itself is smaller): the
/// PSMC QPs (weights up to 71²) end at the iteration limit when asked for 1e-9.
const MU_FLOOR: f64 = 1e-8;

/// How a solve ended (Clarabel's statuses, the reason kept).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Solved,
    /// To `tol_inaccurate`, when the iteration limit came first.
    AlmostSolved,
    MaxIterations,
    /// The time budget ([`Settings::time_limit`]) ran out first.
    MaxTime,
    /// Hard rows that cannot all hold.
    Infeasible,
    /// A non-positive pivot or a non-finite value.
    NumericalError,
}

/// Validated settings with their defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Iterations at most (default 50).
    pub max_iter: u32,
    /// Tolerance of the primal and dual residuals (default 1e-7, relative) and, times
    /// `mu_ratio`, of the complementarity.
    pub tol: f64,
    /// Tolerance of "almost solved" (default 1e-5).
    pub tol_inaccurate: f64,
    /// The complementarity of the warm start (default 1e-4; slacks at least `sqrt(mu0)`):
    /// on a steady flight one iteration with the trial step reaches the tolerance from it. The
    /// controllers choose theirs through [`super::ocp::Layout::warm_mu0`].
    pub mu0: f64,
    /// The complementarity of the second warm start, tried when one of the first one's
    /// checked predictor steps is short (default 1e-1; not tried unless above `mu0`): in a
    /// transient the plan's inputs are still a good start, only further from the central path.
    pub mu0_retry: f64,
    /// A warm start is dropped when a checked predictor step is shorter than this (default
    /// 0.05): the start was too far from the central path. After the warm ones the iteration
    /// starts again from the cold start.
    pub restart_step: f64,
    /// How many of the first warm start's predictor steps are checked against `restart_step`
    /// (default 2; the second warm start's first one is; see the module's docs).
    pub restart_checks: u32,
    /// The first warm start is dropped before its first iteration, for the second one, when
    /// its complementarity is above `restart_mu` times `mu0` (default 10; infinite: never): it
    /// is then far from the central path it was centred on, and its predictor step is short
    /// (see the module's docs).
    pub restart_mu: f64,
    /// Solved needs the complementarity below `mu_ratio tol` (default 0.03; not below 1e-8
    /// unless `tol` is, see `MU_FLOOR`): the barrier's pull on weakly penalised inputs (the
    /// late stages' thrust) is about `mu / (s H_uu)`, which must not move the closed loop.
    pub mu_ratio: f64,
    /// Try the longer step to the fraction `1 - 1e-8` of the boundary, kept when it ends the
    /// solve (default true; see the module's docs). Without it the iteration is the same
    /// up to where the trial would have ended it.
    pub trial_step: bool,
    /// Wall-time budget of a solve in seconds (default infinite: none), checked before each
    /// iteration; when it runs out the solve ends like at the iteration limit, almost solved
    /// or [`Status::MaxTime`]. A finite budget makes the result depend on the machine's speed.
    pub time_limit: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            max_iter: 50,
            tol: 1e-7,
            tol_inaccurate: 1e-5,
            mu0: 1e-4,
            mu0_retry: 1e-1,
            restart_step: 0.05,
            restart_checks: 2,
            restart_mu: 10.0,
            mu_ratio: 0.03,
            trial_step: true,
            time_limit: f64::INFINITY,
        }
    }
}

impl Settings {
    pub fn validated(self) -> Result<Settings, String> {
        if self.max_iter == 0
            || !(self.tol > 0.0 && self.tol_inaccurate >= self.tol && self.tol_inaccurate.is_finite())
            || !(self.mu0 > 0.0 && self.mu0.is_finite())
            || !(self.mu0_retry > 0.0 && self.mu0_retry.is_finite())
            || !(0.0..=1.0).contains(&self.restart_step)
            || !(self.restart_mu >= 1.0)
            || !(self.mu_ratio > 0.0 && self.mu_ratio <= 1.0)
            || !(self.time_limit > 0.0)
        {
            return Err(format!(
                "QP settings: need max_iter >= 1, 0 < tol <= tol_inaccurate, mu0 > 0, mu0_retry > 0, restart_step in [0, 1], restart_mu >= 1, mu_ratio in (0, 1] and time_limit > 0, got {self:?}"
            ));
        }
        Ok(self)
    }
}

/// A hard input row `lo <= g' u <= hi` (either bound may be infinite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputRow {
    pub g: Vector4<f64>,
    pub lo: f64,
    pub hi: f64,
}

/// A soft row of one stage: `lo - e <= c' x <= hi + e`, `e >= 0` (`hi = inf`: lower side only).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftRow<const NX: usize> {
    pub c: SVector<f64, NX>,
    pub lo: f64,
    pub hi: f64,
    pub l1: f64,
    pub l2: f64,
}

/// The figures of a solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Info {
    pub status: Status,
    pub iterations: u32,
    /// The objective at the solution.
    pub objective: f64,
    /// `mu`, primal and dual residuals at the end.
    pub mu: f64,
    pub primal: f64,
    pub dual: f64,
}

/// The unknowns: states, inputs and the soft rows' slacks (flat: row `k` of stage `j` at
/// `soft_at[j] + k`).
#[derive(Clone, Debug)]
struct Point<const NX: usize> {
    x: Vec<SVector<f64, NX>>,
    u: Vec<Vector4<f64>>,
    e: Vec<f64>,
}

impl<const NX: usize> Point<NX> {
    fn new(n: usize, n_soft: usize) -> Point<NX> {
        Point { x: vec![SVector::zeros(); n + 1], u: vec![Vector4::zeros(); n], e: vec![0.0; n_soft] }
    }

    /// A copy of a point of the same sizes, in place (no allocation).
    fn copy_from(&mut self, o: &Point<NX>) {
        self.x.copy_from_slice(&o.x);
        self.u.copy_from_slice(&o.u);
        self.e.copy_from_slice(&o.e);
    }
}

/// Slacks and multipliers of every side of every inequality, in one flat array each (the
/// per-iteration passes run over them without indirection): the input rows' `[lower, upper]`
/// sides first (row `i` of stage `j` at `2 (j ni + i)`), then the soft rows'
/// `[lower, upper, e >= 0]` (row `k` of stage `j` at `2 N ni + 3 (soft_at[j] + k)`). An
/// absent side has `s = lambda = 0`, and its steps are zero.
#[derive(Clone, Debug)]
struct Duals {
    s: Vec<f64>,
    l: Vec<f64>,
}

impl Duals {
    fn new(sides: usize) -> Duals {
        Duals { s: vec![0.0; sides], l: vec![0.0; sides] }
    }

    fn copy_from(&mut self, o: &Duals) {
        self.s.copy_from_slice(&o.s);
        self.l.copy_from_slice(&o.l);
    }
}

/// Sides of an input row and of a soft row.
const IN_SIDES: usize = 2;
const SOFT_SIDES: usize = 3;

/// Where an inequality's first side sits in the flat arrays of [`Duals`] (a copy, so that it
/// serves while the solver's fields are borrowed).
#[derive(Clone, Copy, Debug)]
struct Sides {
    /// Input rows per stage.
    inputs: usize,
    /// The input rows' sides over all stages (the soft rows' start after them).
    input_sides: usize,
}

impl Sides {
    /// Input row `i` of stage `j`.
    fn input(self, j: usize, i: usize) -> usize {
        IN_SIDES * (j * self.inputs + i)
    }

    /// The soft row at `e_at` of the flat slack list (row `k` of stage `j`: `soft_at[j] + k`).
    fn soft(self, e_at: usize) -> usize {
        self.input_sides + SOFT_SIDES * e_at
    }
}

/// The solver: the problem data (written in place by the caller), the workspace, the solution.
#[derive(Clone, Debug)]
pub struct Riccati<const NX: usize> {
    pub settings: Settings,
    // --- data
    pub n: usize,
    pub x0: SVector<f64, NX>,
    pub a: Vec<SMatrix<f64, NX, NX>>,
    pub b: Vec<SMatrix<f64, NX, NU>>,
    pub c: Vec<SVector<f64, NX>>,
    /// Hessian of the stage cost in `x` (`j < N`) and at the end.
    pub q: SMatrix<f64, NX, NX>,
    pub q_terminal: SMatrix<f64, NX, NX>,
    pub qx: Vec<SVector<f64, NX>>,
    /// Diagonal of the input Hessian `R`.
    pub r: Vector4<f64>,
    pub qu: Vec<Vector4<f64>>,
    /// The inputs the iteration starts from (the linearisation point).
    pub u_start: Vec<Vector4<f64>>,
    pub inputs: Vec<InputRow>,
    /// Soft rows of each stage (`soft[0]` is empty: `x_0` is fixed); their number per stage is
    /// fixed at [`Riccati::new`].
    pub soft: Vec<Vec<SoftRow<NX>>>,
    /// Where stage `j`'s soft rows start in the flat slack arrays (`n + 2` prefix sums).
    soft_at: Vec<usize>,
    side_at: Sides,
    /// The structural non-zeros of every `A_j`: the products with `A` skip the zeros (about
    /// half of the entries for our models).
    a_pattern: Pattern<NX>,
    // --- solution
    w: Point<NX>,
    d: Duals,
    /// The multipliers of an earlier solve (laid out as [`Duals`]) for the warm start, and
    /// whether they are one stage behind (the plan shifted since): see [`Riccati::set_prior`].
    prior: Vec<f64>,
    prior_shift: Option<usize>,
    // --- workspace
    /// The point before a trial step.
    w_saved: Point<NX>,
    d_saved: Duals,
    dw: Point<NX>,
    dd: Duals,
    aff: Duals,
    /// `A_j'`, once per solve (the products `A' v` then run down contiguous columns).
    a_t: Vec<SMatrix<f64, NX, NX>>,
    p: Vec<SMatrix<f64, NX, NX>>,
    pv: Vec<SVector<f64, NX>>,
    k_gain: Vec<SMatrix<f64, NU, NX>>,
    /// `P_(j+1) B_j` of the factorisation (the solves' `P B k`).
    pb: Vec<SMatrix<f64, NX, NU>>,
    /// Per iteration, every side's `lambda / s` (0 for an absent side).
    sig: Vec<f64>,
    k_ff: Vec<Vector4<f64>>,
    rb_chol: Vec<Chol4>,
    /// Per soft row (flat): its coefficients' non-zeros (indices, count) and the weight of its
    /// rank-one term.
    soft_nz: Vec<([usize; NX], usize)>,
    soft_wk: Vec<f64>,
    r_mod: Vec<Matrix4<f64>>,
    gx: Vec<SVector<f64, NX>>,
    gu: Vec<Vector4<f64>>,
    /// Per soft row (flat): the eliminated slack's pivot and gradient.
    de_piv: Vec<(f64, f64)>,
    pi: Vec<SVector<f64, NX>>,
    /// Per iteration: the cost's gradient at `w` and every inequality side's residual
    /// `v(w) - s` (laid out as [`Duals`]).
    fx: Vec<SVector<f64, NX>>,
    fu: Vec<Vector4<f64>>,
    res: Vec<f64>,
    /// Per direction: every side's `b_i` (see the module's docs).
    b_side: Vec<f64>,
}

/// `P += sum_k c_k c_k' wk_k` over one stage's soft rows, on their non-zeros.
#[inline(always)]
fn add_soft_terms<const NX: usize>(p: &mut SMatrix<f64, NX, NX>, rows: &[SoftRow<NX>], nz: &[([usize; NX], usize)], wk: &[f64]) {
    for ((r, (nz, m)), wk) in rows.iter().zip(nz).zip(wk) {
        for &a in &nz[..*m] {
            for &b in &nz[..*m] {
                p[(a, b)] += r.c[a] * r.c[b] * wk;
            }
        }
    }
}

/// The Cholesky factor `L` (lower) of a 4x4 symmetric positive definite matrix, with its
/// pivots' reciprocals (the solves multiply by them instead of dividing).
#[derive(Clone, Copy, Debug)]
struct Chol4 {
    l: Matrix4<f64>,
    inv: [f64; NU],
}

impl Chol4 {
    /// The factor of `m`, or `None` (a non-positive or non-finite pivot).
    #[inline(always)]
    fn of(m: &Matrix4<f64>) -> Option<Chol4> {
        let mut l = Matrix4::zeros();
        let mut inv = [0.0; NU];
        for j in 0..NU {
            let mut d = m[(j, j)];
            for k in 0..j {
                d -= l[(j, k)] * l[(j, k)];
            }
            if !(d > 0.0) || !d.is_finite() {
                return None;
            }
            let d = d.sqrt();
            l[(j, j)] = d;
            inv[j] = 1.0 / d;
            for i in j + 1..NU {
                let mut v = m[(i, j)];
                for k in 0..j {
                    v -= l[(i, k)] * l[(j, k)];
                }
                l[(i, j)] = v * inv[j];
            }
        }
        Some(Chol4 { l, inv })
    }

    /// `(L L')^-1 v`.
    #[inline(always)]
    fn solve(&self, v: &Vector4<f64>) -> Vector4<f64> {
        let (l, inv) = (&self.l, &self.inv);
        let mut y = *v;
        for i in 0..NU {
            for k in 0..i {
                y[i] -= l[(i, k)] * y[k];
            }
            y[i] *= inv[i];
        }
        for i in (0..NU).rev() {
            for k in i + 1..NU {
                y[i] -= l[(k, i)] * y[k];
            }
            y[i] *= inv[i];
        }
        y
    }
}

impl<const NX: usize> Riccati<NX> {
    /// A solver for `n` stages with these input rows and soft rows per stage (`soft_rows[j]`
    /// for `j = 0..=n`; `soft_rows[0]` must be empty). The data start at zero.
    pub fn new(n: usize, inputs: Vec<InputRow>, soft_rows: Vec<Vec<SoftRow<NX>>>, settings: Settings) -> Result<Riccati<NX>, String> {
        let settings = settings.validated()?;
        if n == 0 {
            return Err("horizon must be at least 1".into());
        }
        if soft_rows.len() != n + 1 || !soft_rows[0].is_empty() {
            return Err(format!("soft rows: need {} stages with none on stage 0", n + 1));
        }
        let mut soft_at = vec![0];
        for rows in &soft_rows {
            soft_at.push(soft_at.last().copied().unwrap_or(0) + rows.len());
        }
        let n_soft = soft_at[n + 1];
        let side_at = Sides { inputs: inputs.len(), input_sides: IN_SIDES * n * inputs.len() };
        let sides = side_at.soft(n_soft);
        let d = Duals::new(sides);
        Ok(Riccati {
            settings,
            n,
            x0: SVector::zeros(),
            a: vec![SMatrix::zeros(); n],
            b: vec![SMatrix::zeros(); n],
            c: vec![SVector::zeros(); n],
            q: SMatrix::zeros(),
            q_terminal: SMatrix::zeros(),
            qx: vec![SVector::zeros(); n + 1],
            r: Vector4::zeros(),
            qu: vec![Vector4::zeros(); n],
            u_start: vec![Vector4::zeros(); n],
            w: Point::new(n, n_soft),
            prior: vec![0.0; sides],
            prior_shift: None,
            w_saved: Point::new(n, n_soft),
            d_saved: d.clone(),
            dw: Point::new(n, n_soft),
            dd: d.clone(),
            aff: d.clone(),
            d,
            a_t: vec![SMatrix::zeros(); n],
            p: vec![SMatrix::zeros(); n + 1],
            pv: vec![SVector::zeros(); n + 1],
            k_gain: vec![SMatrix::zeros(); n],
            pb: vec![SMatrix::zeros(); n],
            sig: vec![0.0; sides],
            k_ff: vec![Vector4::zeros(); n],
            rb_chol: vec![Chol4 { l: Matrix4::zeros(), inv: [0.0; NU] }; n],
            soft_nz: vec![([0; NX], 0); n_soft],
            soft_wk: vec![0.0; n_soft],
            r_mod: vec![Matrix4::zeros(); n],
            gx: vec![SVector::zeros(); n + 1],
            gu: vec![Vector4::zeros(); n],
            de_piv: vec![(0.0, 0.0); n_soft],
            pi: vec![SVector::zeros(); n + 1],
            fx: vec![SVector::zeros(); n + 1],
            fu: vec![Vector4::zeros(); n],
            res: vec![0.0; sides],
            side_at,
            b_side: vec![0.0; sides],
            soft_at,
            a_pattern: Pattern::dense(),
            inputs,
            soft: soft_rows,
        })
    }

    /// The multipliers of the last solve (every side, laid out as the solver's flat arrays:
    /// the input rows' sides stage by stage, then the soft rows'), for a later warm start.
    pub fn multipliers(&self) -> &[f64] {
        &self.d.l
    }

    /// Warm-start the next solves from the multipliers `l` of an earlier one ([`multipliers`]
    /// of a solver of the same layout), one stage behind when `shifted` (the real-time
    /// iteration's plan moved on since). Ignored (no prior) unless `l` has this layout's
    /// length with finite, non-negative entries.
    ///
    /// [`multipliers`]: Riccati::multipliers
    pub fn set_prior(&mut self, l: &[f64], shifted: bool) {
        if l.len() == self.prior.len() && l.iter().all(|v| v.is_finite() && *v >= 0.0) {
            self.prior.copy_from_slice(l);
            self.prior_shift = Some(usize::from(shifted));
        } else {
            self.prior_shift = None;
        }
    }

    /// The prior multipliers of input row `i`'s sides on stage `j` (stage `j + 1` of a
    /// shifted prior; the last stage repeats), or `None`.
    fn prior_input(&self, j: usize, i: usize) -> Option<[f64; IN_SIDES]> {
        let shift = self.prior_shift?;
        let at = self.side_at.input((j + shift).min(self.n - 1), i);
        Some([self.prior[at], self.prior[at + 1]])
    }

    /// The prior multipliers of soft row `k`'s row sides on stage `j` (from stage `j + 1` of a
    /// shifted prior when that stage has as many soft rows, else from stage `j`), or `None`.
    fn prior_soft(&self, j: usize, k: usize) -> Option<[f64; 2]> {
        let shift = self.prior_shift?;
        let from = if j + shift <= self.n && self.soft[j + shift].len() == self.soft[j].len() { j + shift } else { j };
        let at = self.side_at.soft(self.soft_at[from] + k);
        Some([self.prior[at], self.prior[at + 1]])
    }

    /// Declare the structural non-zeros of `A_j` (`pattern(r, c)`): entries outside it must
    /// be zero in every `A_j` written.
    pub fn set_a_pattern(&mut self, pattern: impl Fn(usize, usize) -> bool) {
        self.a_pattern = Pattern::new(pattern);
    }

    /// The solution's state of stage `j`.
    pub fn x(&self, j: usize) -> &SVector<f64, NX> {
        &self.w.x[j]
    }

    pub fn u(&self, j: usize) -> &Vector4<f64> {
        &self.w.u[j]
    }

    /// The slack of soft row `k` on stage `j`.
    pub fn e(&self, j: usize, k: usize) -> f64 {
        self.w.e[self.soft_at[j] + k]
    }

    #[inline(always)]
    fn q_of(&self, j: usize) -> &SMatrix<f64, NX, NX> {
        if j == self.n {
            &self.q_terminal
        } else {
            &self.q
        }
    }

    /// `v_i(w)` of input row `i` on stage `j`: (lower, upper) sides.
    #[inline(always)]
    fn v_in(&self, w: &Point<NX>, j: usize, i: usize) -> (f64, f64) {
        let g = &self.inputs[i];
        let gu = g.g.dot(&w.u[j]);
        (gu - g.lo, g.hi - gu)
    }

    /// `v_i(w)` of soft row `k` on stage `j`: (lower, upper, e >= 0).
    #[inline(always)]
    fn v_soft(&self, w: &Point<NX>, j: usize, k: usize) -> [f64; 3] {
        let r = &self.soft[j][k];
        let cx = r.c.dot(&w.x[j]);
        let e = w.e[self.soft_at[j] + k];
        [cx + e - r.lo, r.hi + e - cx, e]
    }

    #[inline(always)]
    fn objective(&self) -> f64 {
        let w = &self.w;
        let mut f = 0.0;
        for j in 0..=self.n {
            f += 0.5 * w.x[j].dot(&(self.q_of(j) * w.x[j])) + self.qx[j].dot(&w.x[j]);
            if j < self.n {
                f += 0.5 * w.u[j].component_mul(&self.r).dot(&w.u[j]) + self.qu[j].dot(&w.u[j]);
            }
            for (k, r) in self.soft[j].iter().enumerate() {
                let e = w.e[self.soft_at[j] + k];
                f += r.l1 * e + r.l2 * e * e;
            }
        }
        f
    }

    /// The states of the current inputs through the linear dynamics from `x0` (a start
    /// that satisfies them: every iterate then does).
    #[inline(always)]
    fn simulate(&mut self) {
        self.w.x[0] = self.x0;
        for j in 0..self.n {
            self.w.x[j + 1] = mul(&self.a[j], &self.w.x[j]) + mul(&self.b[j], &self.w.u[j]) + self.c[j];
        }
    }

    /// The start, centred on the complementarity `mu0` ([`Settings::mu0`]): the inputs
    /// `u_start` (the linearisation point: in real-time iteration the previous solution
    /// shifted), the states simulated from them (dynamically feasible), every inequality's
    /// slack at its value (at least `delta = sqrt(mu0)`) and its multiplier `mu0 / s`. A soft
    /// row's slack `e` starts at its violation plus `mu0 / (l1 + 2 l2 violation)`, and the bound
    /// `e >= 0` takes the multiplier that makes the slack's stationarity
    /// `l1 + 2 l2 e = sum lambda` hold (an exact penalty wants about `l1` there), so that the
    /// complementarity of an inactive soft row is about `mu0` too.
    #[inline(always)]
    fn initialise_warm(&mut self, mu0: f64) {
        let n = self.n;
        let delta = mu0.sqrt().min(1.0);
        self.w.u.copy_from_slice(&self.u_start);
        self.simulate();
        let ni = self.inputs.len();
        for j in 0..n {
            for i in 0..ni {
                let (vl, vu) = self.v_in(&self.w, j, i);
                let row = &self.inputs[i];
                let at = self.side_at.input(j, i);
                // a side the prior found active (multiplier above delta) starts at its value or at
                // mu0 / lambda_prior, whichever is larger, with the multiplier mu0 / s: near
                // the prior's multiplier when the side is still active
                let floor = |lp: f64| mu0 / lp.max(delta);
                let (sl, su) = match self.prior_input(j, i) {
                    Some([pl, pu]) => (vl.max(floor(pl)), vu.max(floor(pu))),
                    None => (vl.max(delta), vu.max(delta)),
                };
                self.d.s[at..at + IN_SIDES].copy_from_slice(&[if row.lo.is_finite() { sl } else { 0.0 }, if row.hi.is_finite() { su } else { 0.0 }]);
                self.d.l[at..at + IN_SIDES]
                    .copy_from_slice(&[if row.lo.is_finite() { mu0 / sl } else { 0.0 }, if row.hi.is_finite() { mu0 / su } else { 0.0 }]);
            }
        }
        self.start_soft_rows(mu0);
    }

    /// The soft rows' part of the warm start centred on `mu` (the states given; see
    /// [`Riccati::initialise_warm`]). Tried and dropped: without a prior, flooring the sides at
    /// the margin instead of `sqrt(mu)` (a violated side then takes the multiplier its penalty
    /// wants) lengthened the PSMC and QNMPC transients; with one, the prior decides.
    #[inline(always)]
    fn start_soft_rows(&mut self, mu: f64) {
        let delta = mu.sqrt().min(1.0);
        for j in 0..=self.n {
            for k in 0..self.soft[j].len() {
                let r = self.soft[j][k];
                let cx = r.c.dot(&self.w.x[j]);
                let upper = r.hi.is_finite();
                let viol = (r.lo - cx).max(if upper { cx - r.hi } else { 0.0 }).max(0.0);
                let margin = mu / (r.l1 + 2.0 * r.l2 * viol).max(1.0);
                let e = viol + margin;
                self.w.e[self.soft_at[j] + k] = e;
                let v = self.v_soft(&self.w, j, k);
                let floor = match self.prior_soft(j, k) {
                    Some(lp) => lp.map(|l| mu / l.max(delta)),
                    None => [delta; 2],
                };
                let s = [v[0].max(floor[0]), if upper { v[1].max(floor[1]) } else { 0.0 }, v[2]];
                let (ll, lu) = (mu / s[0], if upper { mu / s[1] } else { 0.0 });
                let le = (r.l1 + 2.0 * r.l2 * e - ll - lu).max(mu / s[2]);
                let at = self.side_at.soft(self.soft_at[j] + k);
                self.d.s[at..at + SOFT_SIDES].copy_from_slice(&s);
                self.d.l[at..at + SOFT_SIDES].copy_from_slice(&[ll, lu, le]);
            }
        }
    }

    /// The cold start (when the warm one is too far from the central path): inputs at the middle of their rows (the reference where the rows allow),
    /// states simulated (dynamically feasible), slacks at the soft rows' violation, every
    /// inequality slack at least 1, multipliers 1.
    #[inline(always)]
    fn initialise_cold(&mut self) {
        let n = self.n;
        for j in 0..n {
            // the unconstrained minimiser of the input cost, pulled inside the rows
            let mut u = Vector4::from_fn(|i, _| if self.r[i] > 0.0 { -self.qu[j][i] / self.r[i] } else { 0.0 });
            for _ in 0..2 {
                for row in &self.inputs {
                    let gg = row.g.norm_squared();
                    if gg == 0.0 {
                        continue;
                    }
                    let (lo, hi) = (row.lo, row.hi);
                    let margin = if lo.is_finite() && hi.is_finite() { 0.05 * (hi - lo) } else { 0.0 };
                    let gu = row.g.dot(&u);
                    let target = gu.clamp(lo + margin, hi - margin);
                    if target.is_finite() && target != gu {
                        u += row.g * ((target - gu) / gg);
                    }
                }
            }
            self.w.u[j] = u;
        }
        self.simulate();
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let r = self.soft[j][k];
                let cx = r.c.dot(&self.w.x[j]);
                self.w.e[self.soft_at[j] + k] = (r.lo - cx).max(cx - r.hi).max(0.0) + 1.0;
            }
        }
        for j in 0..n {
            for i in 0..self.inputs.len() {
                let (vl, vu) = self.v_in(&self.w, j, i);
                let row = &self.inputs[i];
                let at = self.side_at.input(j, i);
                self.d.s[at..at + IN_SIDES]
                    .copy_from_slice(&[if row.lo.is_finite() { vl.max(1.0) } else { 0.0 }, if row.hi.is_finite() { vu.max(1.0) } else { 0.0 }]);
                self.d.l[at..at + IN_SIDES].copy_from_slice(&[if row.lo.is_finite() { 1.0 } else { 0.0 }, if row.hi.is_finite() { 1.0 } else { 0.0 }]);
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let v = self.v_soft(&self.w, j, k);
                let upper = self.soft[j][k].hi.is_finite();
                let at = self.side_at.soft(self.soft_at[j] + k);
                self.d.s[at..at + SOFT_SIDES].copy_from_slice(&[v[0].max(1.0), if upper { v[1].max(1.0) } else { 0.0 }, v[2].max(1.0)]);
                // multipliers that make the slack's stationarity `2 l2 e + l1 = sum lambda` hold
                // at the start: an exact (L1) penalty wants them near l1, not at 1
                let sides = if upper { 3.0 } else { 2.0 };
                let l = ((2.0 * self.soft[j][k].l2 * self.w.e[self.soft_at[j] + k] + self.soft[j][k].l1) / sides).max(1.0);
                self.d.l[at..at + SOFT_SIDES].copy_from_slice(&[l, if upper { l } else { 0.0 }, l]);
            }
        }
    }

    /// The complementarity `mu`: the mean of `s lambda` over the present sides.
    #[inline(always)]
    fn mu(&self) -> f64 {
        let mut sum = 0.0;
        let mut m = 0;
        for (s, l) in self.d.s.iter().zip(&self.d.l) {
            if *s > 0.0 {
                sum += s * l;
                m += 1;
            }
        }
        if m > 0 {
            sum / m as f64
        } else {
            0.0
        }
    }

    /// The complementarity, the primal residual and (once both are within `tol_inaccurate`;
    /// else infinite: it costs a pass over the stages) the dual residual at the current point.
    #[inline(always)]
    fn residuals(&mut self, data_scale: f64) -> (f64, f64, f64) {
        let mu = self.mu();
        let primal = self.evaluate();
        let loose = self.settings.tol_inaccurate;
        let dual = if mu <= loose && primal <= loose * data_scale { self.dual_residual() } else { f64::INFINITY };
        (mu, primal, dual)
    }

    /// At the current point: the cost's gradient, every inequality's residual `v(w) - s`;
    /// returns the largest residual (the primal one).
    #[inline(always)]
    fn evaluate(&mut self) -> f64 {
        let n = self.n;
        let ni = self.inputs.len();
        for j in 0..=n {
            self.fx[j] = mul(self.q_of(j), &self.w.x[j]) + self.qx[j];
        }
        for j in 0..n {
            self.fu[j] = self.w.u[j].component_mul(&self.r) + self.qu[j];
        }
        let mut worst: f64 = 0.0;
        let mut at = 0;
        for j in 0..n {
            for i in 0..ni {
                let (vl, vu) = self.v_in(&self.w, j, i);
                for (side, v) in [vl, vu].into_iter().enumerate() {
                    let s = self.d.s[at + side];
                    let r = if s > 0.0 { v - s } else { 0.0 };
                    worst = worst.max(r.abs());
                    self.res[at + side] = r;
                }
                at += IN_SIDES;
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let v = self.v_soft(&self.w, j, k);
                for (side, v) in v.into_iter().enumerate() {
                    let s = self.d.s[at + side];
                    let r = if s > 0.0 { v - s } else { 0.0 };
                    worst = worst.max(r.abs());
                    self.res[at + side] = r;
                }
                at += SOFT_SIDES;
            }
        }
        worst
    }

    /// `A_j' v` (from the transposes [`Riccati::solve`] made).
    #[inline(always)]
    fn a_transpose_times(&self, j: usize, v: &SVector<f64, NX>) -> SVector<f64, NX> {
        mul(&self.a_t[j], v)
    }

    /// The dual residual: with the costates chosen so that the states' stationarity holds, the
    /// largest violation of the inputs' and the slacks' stationarity, relative to the size of
    /// the gradient (at least 1).
    #[inline(always)]
    fn dual_residual(&mut self) -> f64 {
        let n = self.n;
        let mut worst: f64 = 0.0;
        let mut scale: f64 = 1.0;
        // gradient of the Lagrangian in x_j (without the dynamics' terms)
        for j in (1..=n).rev() {
            let mut g = self.fx[j];
            scale = scale.max(g.amax());
            for (k, r) in self.soft[j].iter().enumerate() {
                let at = self.side_at.soft(self.soft_at[j] + k);
                let l = &self.d.l[at..at + SOFT_SIDES];
                g -= r.c * (l[0] - l[1]);
                let ge = 2.0 * r.l2 * self.w.e[self.soft_at[j] + k] + r.l1 - (l[0] + l[1] + l[2]);
                worst = worst.max(ge.abs());
            }
            self.pi[j] = if j == n { -g } else { self.a_transpose_times(j, &self.pi[j + 1]) - g };
        }
        for j in 0..n {
            let mut g = self.fu[j];
            scale = scale.max(g.amax());
            for (i, row) in self.inputs.iter().enumerate() {
                let at = self.side_at.input(j, i);
                g -= row.g * (self.d.l[at] - self.d.l[at + 1]);
            }
            g -= mul(&self.pi[j + 1].transpose(), &self.b[j]).transpose();
            worst = worst.max(g.amax());
        }
        worst / scale
    }

    /// The soft rows' non-zero coefficients (once per solve: a row's `c` is fixed within it;
    /// a state bound has one, an obstacle row three).
    fn find_soft_nonzeros(&mut self) {
        for (e_at, r) in self.soft.iter().flatten().enumerate() {
            let (nz, m) = &mut self.soft_nz[e_at];
            *m = 0;
            for (i, v) in r.c.iter().enumerate() {
                if *v != 0.0 {
                    nz[*m] = i;
                    *m += 1;
                }
            }
        }
    }

    /// Stage Hessians and the factorisation for the current `Sigma` (the eliminated slacks'
    /// pivots kept for the solves). `false` on a non-positive pivot or a non-finite entry.
    #[inline(always)]
    fn factor(&mut self) -> bool {
        let n = self.n;
        // every side's Sigma = lambda / s (0 for an absent side), once per iteration
        for (sig, (s, l)) in self.sig.iter_mut().zip(self.d.s.iter().zip(&self.d.l)) {
            *sig = if *s > 0.0 { l / s } else { 0.0 };
        }
        // the soft rows' eliminated slacks: their pivots, and the weights of their rank-one terms
        // `c c' wk` on the stage Hessians (added in the recursion)
        for j in 0..=n {
            for (k, r) in self.soft[j].iter().enumerate() {
                let e_at = self.soft_at[j] + k;
                let at = self.side_at.soft(e_at);
                let sig = &self.sig[at..at + SOFT_SIDES];
                let de = 2.0 * r.l2 + sig[0] + sig[1] + sig[2];
                let cross = sig[0] - sig[1];
                let wk = sig[0] + sig[1] - cross * cross / de;
                if !wk.is_finite() {
                    return false;
                }
                self.soft_wk[e_at] = wk;
                self.de_piv[e_at] = (de, cross);
            }
        }
        for j in 0..n {
            let mut rm = Matrix4::from_diagonal(&self.r);
            for (i, row) in self.inputs.iter().enumerate() {
                let at = self.side_at.input(j, i);
                let sig = self.sig[at] + self.sig[at + 1];
                rm += row.g * row.g.transpose() * sig;
            }
            self.r_mod[j] = rm;
        }
        self.p[n].copy_from(&self.q_terminal);
        let at = self.soft_at[n]..self.soft_at[n + 1];
        add_soft_terms(&mut self.p[n], &self.soft[n], &self.soft_nz[at.clone()], &self.soft_wk[at]);
        for j in (0..n).rev() {
            let (head, tail) = self.p.split_at_mut(j + 1);
            let p1 = &tail[0];
            let a = &self.a[j];
            let pb = mul(p1, &self.b[j]);
            let pbt = pb.transpose();
            let rb = self.r_mod[j] + mul(&pbt, &self.b[j]);
            // near the solution some Sigma entries reach 1e12 and round-off can cost the last
            // pivot: a relative 1e-12 on the diagonal restores it (the step changes by as much)
            let Some(ch) = Chol4::of(&rb).or_else(|| Chol4::of(&(rb + Matrix4::identity() * (1e-12 * rb.diagonal().amax())))) else { return false };
            // Sb = (P B)' A over A's non-zeros; Y = L^-1 Sb, so Sb' Rb^-1 Sb = Y'Y and K = -L^-T Y
            let mut y = mul_sparse(&pbt, a, &self.a_pattern);
            let (ld, inv) = (&ch.l.data.0, &ch.inv);
            for (col, kc) in y.data.0.iter_mut().zip(self.k_gain[j].data.0.iter_mut()) {
                // forward substitution (column-major: `ld[k][i]` is `L[i, k]`)
                for i in 0..NU {
                    for k in 0..i {
                        col[i] -= ld[k][i] * col[k];
                    }
                    col[i] *= inv[i];
                }
                // back substitution gives Rb^-1 Sb's column
                let mut x = *col;
                for i in (0..NU).rev() {
                    for k in i + 1..NU {
                        x[i] -= ld[i][k] * x[k];
                    }
                    x[i] *= inv[i];
                }
                *kc = x.map(|v| -v);
            }
            self.pb[j] = pb;
            if j > 0 {
                // P_j = Q~ + A'PA - Y'Y over A's non-zeros, the upper triangle mirrored (P_j is
                // exactly symmetric)
                let pa = mul_sparse(p1, a, &self.a_pattern);
                let (qd, ad, pad, yd) = (&self.q.data.0, &a.data.0, &pa.data.0, &y.data.0);
                let pd = &mut head[j].data.0;
                let mut finite = true;
                for c1 in 0..NX {
                    let rows = &self.a_pattern.rows[c1][..self.a_pattern.count[c1]];
                    for c2 in c1..NX {
                        let mut v = qd[c2][c1];
                        for &r in rows {
                            v += ad[c1][r] * pad[c2][r];
                        }
                        for i in 0..NU {
                            v -= yd[c1][i] * yd[c2][i];
                        }
                        finite &= v.is_finite();
                        pd[c2][c1] = v;
                        pd[c1][c2] = v;
                    }
                }
                if !finite {
                    return false;
                }
                let at = self.soft_at[j]..self.soft_at[j + 1];
                add_soft_terms(&mut head[j], &self.soft[j], &self.soft_nz[at.clone()], &self.soft_wk[at]);
            }
            self.rb_chol[j] = ch;
        }
        true
    }

    /// Gradients of the LQ subproblem for the targets `t` of the complementarity (per
    /// inequality: `t_i = sigma mu - dS dLambda`), then the direction `dw`, `dd`.
    #[inline(always)]
    fn direction(&mut self, sigma_mu: f64, corrector: bool) {
        let n = self.n;
        let side_at = self.side_at;
        // b_i = t_i / s_i - Sigma_i r_i = (t_i - lambda_i r_i) / s_i (r_i = v_i(w) - s_i, cached)
        for (i, b) in self.b_side.iter_mut().enumerate() {
            let s = self.d.s[i];
            *b = if s > 0.0 {
                let corr = if corrector { self.aff.s[i] * self.aff.l[i] } else { 0.0 };
                (sigma_mu - corr - self.d.l[i] * self.res[i]) / s
            } else {
                0.0
            };
        }
        // gradients: grad f(w) - G' b
        for j in 0..=n {
            let mut g = self.fx[j];
            for k in 0..self.soft[j].len() {
                let r = &self.soft[j][k];
                let e_at = self.soft_at[j] + k;
                let b = &self.b_side[side_at.soft(e_at)..][..SOFT_SIDES];
                let ge = 2.0 * r.l2 * self.w.e[e_at] + r.l1 - (b[0] + b[1] + b[2]);
                let (de, cross) = self.de_piv[e_at];
                g += r.c * (-(b[0] - b[1]) - cross * ge / de);
                // keep what the slack's own step needs
                self.dw.e[e_at] = ge;
            }
            self.gx[j] = g;
        }
        for j in 0..n {
            let mut g = self.fu[j];
            for (i, row) in self.inputs.iter().enumerate() {
                let at = side_at.input(j, i);
                g -= row.g * (self.b_side[at] - self.b_side[at + 1]);
            }
            self.gu[j] = g;
        }
        // backward: p_N = g_N; k_j = -Rb^-1 (g_u + B' p_(j+1)); p_j = g_x + A' (p + P B k)
        self.pv[n] = self.gx[n];
        for j in (0..n).rev() {
            let rhs = self.gu[j] + mul(&self.pv[j + 1].transpose(), &self.b[j]).transpose();
            let kf = -self.rb_chol[j].solve(&rhs);
            self.k_ff[j] = kf;
            if j > 0 {
                let pbk = mul(&self.pb[j], &kf);
                self.pv[j] = self.gx[j] + self.a_transpose_times(j, &(self.pv[j + 1] + pbk));
            }
        }
        // forward
        self.dw.x[0] = SVector::zeros();
        for j in 0..n {
            let du = mul(&self.k_gain[j], &self.dw.x[j]) + self.k_ff[j];
            self.dw.u[j] = du;
            self.dw.x[j + 1] = mul(&self.a[j], &self.dw.x[j]) + mul(&self.b[j], &du);
        }
        // the slacks' steps, then every inequality side's dv = G dw (into ds), then ds and dlambda
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let e_at = self.soft_at[j] + k;
                let (de, cross) = self.de_piv[e_at];
                let ge = self.dw.e[e_at];
                self.dw.e[e_at] = -(ge + cross * self.soft[j][k].c.dot(&self.dw.x[j])) / de;
            }
        }
        for j in 0..n {
            for (i, row) in self.inputs.iter().enumerate() {
                let at = side_at.input(j, i);
                let gdu = row.g.dot(&self.dw.u[j]);
                self.dd.s[at] = gdu;
                self.dd.s[at + 1] = -gdu;
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let e_at = self.soft_at[j] + k;
                let cdx = self.soft[j][k].c.dot(&self.dw.x[j]);
                let de = self.dw.e[e_at];
                self.dd.s[side_at.soft(e_at)..][..SOFT_SIDES].copy_from_slice(&[cdx + de, de - cdx, de]);
            }
        }
        let dd = &mut self.dd;
        for (i, (ds, dl)) in dd.s.iter_mut().zip(dd.l.iter_mut()).enumerate() {
            let (s, l) = (self.d.s[i], self.d.l[i]);
            if s > 0.0 {
                let step = *ds + self.res[i];
                let corr = if corrector { self.aff.s[i] * self.aff.l[i] } else { 0.0 };
                *ds = step;
                *dl = (sigma_mu - corr - l * step) / s - l;
            } else {
                *ds = 0.0;
                *dl = 0.0;
            }
        }
    }

    /// Largest step in (0, 1] keeping `s + a ds` and `lambda + a dlambda` at least `(1 - tau)`
    /// of their values: `tau` times the largest `b` (at most `1 / tau`) with `v + b dv >= 0`
    /// for every slack and multiplier `v`. A side blocks the current `b` only when `v + b dv`
    /// is negative, which is rare once `b` is small, so the test is a well-predicted branch
    /// and the division is made only then (an absent side's `v = dv = 0` never blocks).
    #[inline(always)]
    fn step_length(&self, tau: f64) -> f64 {
        let mut b = 1.0 / tau;
        for (((s, l), ds), dl) in self.d.s.iter().zip(&self.d.l).zip(&self.dd.s).zip(&self.dd.l) {
            if s + b * ds < 0.0 {
                b = -s / ds;
            }
            if l + b * dl < 0.0 {
                b = -l / dl;
            }
        }
        (tau * b).min(1.0)
    }

    /// `mu` after a step of `alpha` along the current direction (the predictor's estimate).
    #[inline(always)]
    fn mu_after(&self, alpha: f64) -> f64 {
        let mut sum = 0.0;
        let mut m = 0usize;
        for (((s, l), ds), dl) in self.d.s.iter().zip(&self.d.l).zip(&self.dd.s).zip(&self.dd.l) {
            if *s > 0.0 {
                sum += (s + alpha * ds) * (l + alpha * dl);
                m += 1;
            }
        }
        if m > 0 {
            sum / m as f64
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn take_step(&mut self, alpha: f64) {
        for j in 0..=self.n {
            self.w.x[j] += self.dw.x[j] * alpha;
        }
        for (e, de) in self.w.e.iter_mut().zip(&self.dw.e) {
            *e += de * alpha;
        }
        for j in 0..self.n {
            self.w.u[j] += self.dw.u[j] * alpha;
        }
        for (((s, l), ds), dl) in self.d.s.iter_mut().zip(self.d.l.iter_mut()).zip(&self.dd.s).zip(&self.dd.l) {
            if *s > 0.0 {
                *s += alpha * ds;
                *l += alpha * dl;
            }
        }
    }

    /// Solve the QP with the current data: on a CPU with AVX2 the iteration compiled for it
    /// ([`super::kernels`] says why and why the result is the same bit for bit), else for the
    /// x86-64 baseline.
    pub fn solve(&mut self) -> Info {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: `solve_avx2` needs AVX2, which this CPU has (checked just above)
            return unsafe { self.solve_avx2() };
        }
        self.solve_baseline()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(crate) fn solve_avx2(&mut self) -> Info {
        self.solve_baseline()
    }

    /// Both versions of [`Riccati::solve`] on copies of this solver: per version its status,
    /// iterations and the bits of the end point's every entry (states, inputs, slacks, every
    /// side's slack and multiplier) and of `mu`, the residuals and the objective.
    #[cfg(all(test, target_arch = "x86_64"))]
    pub(crate) fn both_versions(&self) -> [(Status, u32, Vec<u64>); 2] {
        let bits = |r: &Riccati<NX>, i: Info| {
            let w = &r.w;
            let entries = w.x.iter().flat_map(|x| x.iter()).chain(w.u.iter().flat_map(|u| u.iter())).chain(&w.e).chain(&r.d.s).chain(&r.d.l);
            (i.status, i.iterations, entries.chain(&[i.mu, i.primal, i.dual, i.objective]).map(|v| v.to_bits()).collect())
        };
        let (mut base, mut avx2) = (self.clone(), self.clone());
        assert!(std::arch::is_x86_feature_detected!("avx2"), "the AVX2 version needs a CPU with AVX2");
        let ib = base.solve_baseline();
        // SAFETY: this CPU has AVX2 (asserted above)
        let ia = unsafe { avx2.solve_avx2() };
        [bits(&base, ib), bits(&avx2, ia)]
    }

    /// The iteration, inlined with everything it calls per iteration into both versions of
    /// [`Riccati::solve`].
    #[inline(always)]
    pub(crate) fn solve_baseline(&mut self) -> Info {
        let mut info = Info { status: Status::MaxIterations, iterations: 0, objective: f64::NAN, mu: f64::NAN, primal: f64::NAN, dual: f64::NAN };
        if self.inputs.iter().any(|r| r.lo > r.hi || r.lo.is_nan() || r.hi.is_nan())
            || self.soft.iter().flatten().any(|r| r.lo.is_nan() || r.hi.is_nan() || r.lo == f64::INFINITY)
        {
            info.status = Status::Infeasible;
            return info;
        }
        // the data are written in place; the soft rows' number per stage is fixed at `new`
        if self.soft.len() != self.n + 1 || self.soft.iter().zip(self.soft_at.windows(2)).any(|(rows, at)| rows.len() != at[1] - at[0]) {
            info.status = Status::NumericalError;
            return info;
        }
        for (at, a) in self.a_t.iter_mut().zip(&self.a) {
            a.transpose_to(at);
        }
        self.find_soft_nonzeros();
        self.initialise_warm(self.settings.mu0);
        // the current start's predictor steps still to check against `restart_step`
        let mut checks = self.settings.restart_checks;
        // the warm starts still to try after the first (the retry only above mu0)
        let mut retry = self.settings.mu0_retry > self.settings.mu0;
        if retry && self.mu() > self.settings.restart_mu * self.settings.mu0 {
            // off-centre from the outset: the second warm start at once
            retry = false;
            checks = 1;
            self.initialise_warm(self.settings.mu0_retry);
        }
        let data_scale = 1.0 + self.inputs.iter().flat_map(|r| [r.lo, r.hi]).filter(|v| v.is_finite()).fold(0.0, |a: f64, v| a.max(v.abs()));
        let tol = self.settings.tol;
        // the complementarity's tolerance, not below what round-off lets the iteration reach
        let mu_tol = (self.settings.mu_ratio * tol).max(MU_FLOOR.min(tol));
        let loose = self.settings.tol_inaccurate;
        // residuals (mu, primal, dual) within the complementarity's and the residuals' tolerances
        let within = |(mu, primal, dual): (f64, f64, f64), t_mu: f64, t: f64| mu <= t_mu && primal <= t * data_scale && dual <= t;
        // the clock only with a budget (a solve without one reads no clock)
        let started = self.settings.time_limit.is_finite().then(std::time::Instant::now);
        let mut out_of_time = false;
        for it in 0..self.settings.max_iter {
            let (mu, primal, dual) = self.residuals(data_scale);
            info = Info { iterations: it, mu, primal, dual, ..info };
            if !(mu.is_finite() && primal.is_finite()) || dual.is_nan() {
                info.status = Status::NumericalError;
                return info;
            }
            if within((mu, primal, dual), mu_tol, tol) {
                info.status = Status::Solved;
                info.objective = self.objective();
                return info;
            }
            if started.is_some_and(|t| t.elapsed().as_secs_f64() > self.settings.time_limit) {
                out_of_time = true;
                break;
            }
            if !self.factor() {
                // a pivot lost to round-off near the solution: accept it when it is close
                info.status = if within((mu, primal, dual), loose, loose) { Status::AlmostSolved } else { Status::NumericalError };
                info.objective = self.objective();
                return info;
            }
            // predictor
            self.direction(0.0, false);
            let alpha_aff = self.step_length(1.0);
            if checks > 0 && alpha_aff < self.settings.restart_step {
                // the warm start is far from the central path: the second warm start (its
                // first step checked), then the cold one
                if retry {
                    retry = false;
                    checks = 1;
                    self.initialise_warm(self.settings.mu0_retry);
                } else {
                    checks = 0;
                    self.initialise_cold();
                }
                info.iterations = it + 1;
                continue;
            }
            checks = checks.saturating_sub(1);
            let mu_aff = self.mu_after(alpha_aff);
            let sigma = if mu > 0.0 { (mu_aff / mu).clamp(0.0, 1.0).powi(3) } else { 0.0 };
            // Mehrotra's correction uses the full affine step's products
            std::mem::swap(&mut self.aff, &mut self.dd);
            // the target, not below a tenth of the tolerance: further down the barrier terms
            // dwarf the rest and the dual residual stalls (a PSMC transient at qp_tol 1e-8
            // reached the iteration limit with mu at 1e-28)
            self.direction((sigma * mu).max(TARGET_FLOOR * mu_tol), true);
            let alpha = self.step_length(0.99);
            // a longer trial step, to the fraction TRIAL_FRACTION of the boundary: kept when it
            // ends the solve (near the solution the inactive multipliers then reach zero in one
            // step instead of a hundredth per step), else taken back to `alpha`
            let reach = if self.settings.trial_step { self.step_length(TRIAL_FRACTION) } else { alpha };
            // tried only when its complementarity, known before the step (`mu_after` is the
            // same sum the step's `mu` makes, bit for bit), is within the tolerance: else it
            // cannot end the solve, and the residuals and copies it costs are saved (4-7% of
            // the QP time on closed-loop QPs of the three controllers, the same results bit
            // for bit)
            if reach > alpha && self.mu_after(reach) <= mu_tol {
                // the point is kept to return to exactly (a step back differs by round-off,
                // which a hard QP's later iterations amplify)
                self.w_saved.copy_from(&self.w);
                self.d_saved.copy_from(&self.d);
                self.take_step(reach);
                let (mu, primal, dual) = self.residuals(data_scale);
                if within((mu, primal, dual), mu_tol, tol) {
                    info = Info { iterations: it + 1, mu, primal, dual, status: Status::Solved, objective: self.objective() };
                    return info;
                }
                std::mem::swap(&mut self.w, &mut self.w_saved);
                std::mem::swap(&mut self.d, &mut self.d_saved);
            }
            self.take_step(alpha);
            info.iterations = it + 1;
        }
        let mu = self.mu();
        let primal = self.evaluate();
        let dual = self.dual_residual();
        info = Info { mu, primal, dual, ..info };
        info.status = if within((mu, primal, dual), loose, loose) {
            Status::AlmostSolved
        } else if out_of_time {
            Status::MaxTime
        } else if mu <= loose && dual <= loose && primal > loose * data_scale {
            Status::Infeasible
        } else {
            Status::MaxIterations
        };
        info.objective = self.objective();
        info
    }
}
