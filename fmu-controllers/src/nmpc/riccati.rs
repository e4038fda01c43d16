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
//! solution shifted, which the FMU state holds), centred on a small complementarity `mu0`:
//! on a steady flight three to four iterations reach the tolerance, where a cold start (slacks and
//! multipliers of order one) needed eight. When the first predictor step is shorter than
//! `restart_step` the start was too far from the central path (a transient, a new reference)
//! and the iteration starts again from the cold start; the iteration it cost is counted.
//! Nothing of an earlier solve is kept in the solver, so a restored FMU state solves alike.
//!
//! **Ending.** Solved when the primal residual `max |v(w) - s|` and the dual residual (the
//! inputs' stationarity with the costates of the dynamics) are below `tol` (relative to the
//! bounds' and the linear cost's size) and the complementarity `mu = s'lambda / m` below
//! `mu_ratio tol` (see [`Settings::mu_ratio`]); almost solved below `tol_inaccurate`
//! when the iterations run out; otherwise the iteration limit, an infeasible problem (hard rows
//! with `lo > hi`, or the primal residual stuck while the rest converged), or a numerical error
//! (a non-positive pivot, a non-finite value). The hard rows' consistency `lo <= hi` is exact
//! feasibility for the row families the controllers use (the rotor set, whose rows are the
//! invertible allocation, and the box).

use nalgebra::{Matrix4, SMatrix, SVector, Vector4};

use super::kernels::{mul, mul_sparse, Pattern};

pub const NU: usize = 4;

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
    /// The complementarity of the warm start (default 1e-2; slacks at least `sqrt(mu0)`).
    pub mu0: f64,
    /// The warm start is dropped for the cold one when the first predictor step is shorter
    /// than this (default 0.05): the start was too far from the central path.
    pub restart_step: f64,
    /// Solved needs the complementarity below `mu_ratio tol` (default 0.03; not below 1e-8
    /// unless `tol` is, see `MU_FLOOR`): the barrier's
    /// pull on weakly penalised inputs (the late stages' thrust) is about `mu / (s H_uu)`, and
    /// ending at `mu = tol` moved the 85° recovery's closed loop by 5% in PRMSE (at 0.1 by
    /// 1.7%, at 0.05 and 0.03 by less than 1e-6 relative; 3.1 against 2.7 iterations there).
    pub mu_ratio: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { max_iter: 50, tol: 1e-7, tol_inaccurate: 1e-5, mu0: 1e-2, restart_step: 0.05, mu_ratio: 0.03 }
    }
}

impl Settings {
    pub fn validated(self) -> Result<Settings, String> {
        if self.max_iter == 0
            || !(self.tol > 0.0 && self.tol_inaccurate >= self.tol && self.tol_inaccurate.is_finite())
            || !(self.mu0 > 0.0 && self.mu0.is_finite())
            || !(0.0..=1.0).contains(&self.restart_step)
            || !(self.mu_ratio > 0.0 && self.mu_ratio <= 1.0)
        {
            return Err(format!(
                "QP settings: need max_iter >= 1, 0 < tol <= tol_inaccurate, mu0 > 0, restart_step in [0, 1] and mu_ratio in (0, 1], got {self:?}"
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

/// One stage's unknowns: state, input, soft slacks.
#[derive(Clone, Debug)]
struct Point<const NX: usize> {
    x: Vec<SVector<f64, NX>>,
    u: Vec<Vector4<f64>>,
    /// Per stage, per soft row.
    e: Vec<Vec<f64>>,
}

impl<const NX: usize> Point<NX> {
    fn new(n: usize, soft: &[Vec<SoftRow<NX>>]) -> Point<NX> {
        Point { x: vec![SVector::zeros(); n + 1], u: vec![Vector4::zeros(); n], e: soft.iter().map(|s| vec![0.0; s.len()]).collect() }
    }
}

/// Slacks and multipliers of the inequalities, by kind. Input rows: `[lower, upper]` per row
/// and stage; soft rows: `[lower, upper, e >= 0]` per row of each stage. An absent side has
/// `s = lambda = 0` and is skipped.
#[derive(Clone, Debug)]
struct Duals {
    s_in: Vec<[f64; 2]>,
    l_in: Vec<[f64; 2]>,
    s_soft: Vec<Vec<[f64; 3]>>,
    l_soft: Vec<Vec<[f64; 3]>>,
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
    /// Soft rows of each stage (`soft[0]` is empty: `x_0` is fixed).
    pub soft: Vec<Vec<SoftRow<NX>>>,
    /// The structural non-zeros of every `A_j`: the products with `A` skip the zeros (about
    /// half of the entries for our models).
    a_pattern: Pattern<NX>,
    // --- solution
    w: Point<NX>,
    d: Duals,
    // --- workspace
    dw: Point<NX>,
    dd: Duals,
    aff: Duals,
    p: Vec<SMatrix<f64, NX, NX>>,
    pv: Vec<SVector<f64, NX>>,
    k_gain: Vec<SMatrix<f64, NU, NX>>,
    k_ff: Vec<Vector4<f64>>,
    rb_chol: Vec<Matrix4<f64>>,
    q_mod: Vec<SMatrix<f64, NX, NX>>,
    r_mod: Vec<Matrix4<f64>>,
    gx: Vec<SVector<f64, NX>>,
    gu: Vec<Vector4<f64>>,
    /// Per stage and soft row: the eliminated slack's pivot and gradient.
    de_piv: Vec<Vec<(f64, f64)>>,
    pi: Vec<SVector<f64, NX>>,
    /// Per iteration: the cost's gradient at `w` and every inequality's residual `v(w) - s`.
    fx: Vec<SVector<f64, NX>>,
    fu: Vec<Vector4<f64>>,
    r_in: Vec<[f64; 2]>,
    r_soft: Vec<Vec<[f64; 3]>>,
}

/// Cholesky factor (lower) of a 4x4 symmetric positive definite matrix, or `None`.
fn chol4(m: &Matrix4<f64>) -> Option<Matrix4<f64>> {
    let mut l = Matrix4::zeros();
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
        for i in j + 1..NU {
            let mut v = m[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = v / d;
        }
    }
    Some(l)
}

/// Solve `L L' y = v` with the factor `l`.
fn chol4_solve(l: &Matrix4<f64>, v: &Vector4<f64>) -> Vector4<f64> {
    let mut y = *v;
    for i in 0..NU {
        for k in 0..i {
            y[i] -= l[(i, k)] * y[k];
        }
        y[i] /= l[(i, i)];
    }
    for i in (0..NU).rev() {
        for k in i + 1..NU {
            y[i] -= l[(k, i)] * y[k];
        }
        y[i] /= l[(i, i)];
    }
    y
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
        let duals = |soft: &[Vec<SoftRow<NX>>]| Duals {
            s_in: vec![[0.0; 2]; n * inputs.len()],
            l_in: vec![[0.0; 2]; n * inputs.len()],
            s_soft: soft.iter().map(|s| vec![[0.0; 3]; s.len()]).collect(),
            l_soft: soft.iter().map(|s| vec![[0.0; 3]; s.len()]).collect(),
        };
        let d = duals(&soft_rows);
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
            w: Point::new(n, &soft_rows),
            dw: Point::new(n, &soft_rows),
            dd: d.clone(),
            aff: d.clone(),
            d,
            p: vec![SMatrix::zeros(); n + 1],
            pv: vec![SVector::zeros(); n + 1],
            k_gain: vec![SMatrix::zeros(); n],
            k_ff: vec![Vector4::zeros(); n],
            rb_chol: vec![Matrix4::zeros(); n],
            q_mod: vec![SMatrix::zeros(); n + 1],
            r_mod: vec![Matrix4::zeros(); n],
            gx: vec![SVector::zeros(); n + 1],
            gu: vec![Vector4::zeros(); n],
            de_piv: soft_rows.iter().map(|s| vec![(0.0, 0.0); s.len()]).collect(),
            pi: vec![SVector::zeros(); n + 1],
            fx: vec![SVector::zeros(); n + 1],
            fu: vec![Vector4::zeros(); n],
            r_in: vec![[0.0; 2]; n * inputs.len()],
            r_soft: soft_rows.iter().map(|s| vec![[0.0; 3]; s.len()]).collect(),
            a_pattern: Pattern::dense(),
            inputs,
            soft: soft_rows,
        })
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
        self.w.e[j][k]
    }

    fn q_of(&self, j: usize) -> &SMatrix<f64, NX, NX> {
        if j == self.n {
            &self.q_terminal
        } else {
            &self.q
        }
    }

    /// `v_i(w)` of input row `i` on stage `j`: (lower, upper) sides.
    fn v_in(&self, w: &Point<NX>, j: usize, i: usize) -> (f64, f64) {
        let g = &self.inputs[i];
        let gu = g.g.dot(&w.u[j]);
        (gu - g.lo, g.hi - gu)
    }

    /// `v_i(w)` of soft row `k` on stage `j`: (lower, upper, e >= 0).
    fn v_soft(&self, w: &Point<NX>, j: usize, k: usize) -> [f64; 3] {
        let r = &self.soft[j][k];
        let cx = r.c.dot(&w.x[j]);
        let e = w.e[j][k];
        [cx + e - r.lo, r.hi + e - cx, e]
    }

    fn objective(&self) -> f64 {
        let w = &self.w;
        let mut f = 0.0;
        for j in 0..=self.n {
            f += 0.5 * w.x[j].dot(&(self.q_of(j) * w.x[j])) + self.qx[j].dot(&w.x[j]);
            if j < self.n {
                f += 0.5 * w.u[j].component_mul(&self.r).dot(&w.u[j]) + self.qu[j].dot(&w.u[j]);
            }
            for (k, r) in self.soft[j].iter().enumerate() {
                let e = w.e[j][k];
                f += r.l1 * e + r.l2 * e * e;
            }
        }
        f
    }

    /// The states of the current inputs through the linear dynamics from `x0` (a start
    /// that satisfies them: every iterate then does).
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
    fn initialise_warm(&mut self) {
        let n = self.n;
        let mu0 = self.settings.mu0;
        let delta = mu0.sqrt().min(1.0);
        self.w.u.copy_from_slice(&self.u_start);
        self.simulate();
        let ni = self.inputs.len();
        for j in 0..n {
            for i in 0..ni {
                let (vl, vu) = self.v_in(&self.w, j, i);
                let row = &self.inputs[i];
                let idx = j * ni + i;
                let (sl, su) = (vl.max(delta), vu.max(delta));
                self.d.s_in[idx] = [if row.lo.is_finite() { sl } else { 0.0 }, if row.hi.is_finite() { su } else { 0.0 }];
                self.d.l_in[idx] = [if row.lo.is_finite() { mu0 / sl } else { 0.0 }, if row.hi.is_finite() { mu0 / su } else { 0.0 }];
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let r = self.soft[j][k];
                let cx = r.c.dot(&self.w.x[j]);
                let upper = r.hi.is_finite();
                let viol = (r.lo - cx).max(if upper { cx - r.hi } else { 0.0 }).max(0.0);
                let e = viol + mu0 / (r.l1 + 2.0 * r.l2 * viol).max(1.0);
                self.w.e[j][k] = e;
                let v = self.v_soft(&self.w, j, k);
                let s = [v[0].max(delta), if upper { v[1].max(delta) } else { 0.0 }, v[2]];
                let (ll, lu) = (mu0 / s[0], if upper { mu0 / s[1] } else { 0.0 });
                let le = (r.l1 + 2.0 * r.l2 * e - ll - lu).max(mu0 / s[2]);
                self.d.s_soft[j][k] = s;
                self.d.l_soft[j][k] = [ll, lu, le];
            }
        }
    }

    /// The cold start (when the warm one is too far from the central path): inputs at the middle of their rows (the reference where the rows allow),
    /// states simulated (dynamically feasible), slacks at the soft rows' violation, every
    /// inequality slack at least 1, multipliers 1.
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
                self.w.e[j][k] = (r.lo - cx).max(cx - r.hi).max(0.0) + 1.0;
            }
        }
        for j in 0..n {
            for i in 0..self.inputs.len() {
                let (vl, vu) = self.v_in(&self.w, j, i);
                let row = &self.inputs[i];
                let idx = j * self.inputs.len() + i;
                self.d.s_in[idx] = [if row.lo.is_finite() { vl.max(1.0) } else { 0.0 }, if row.hi.is_finite() { vu.max(1.0) } else { 0.0 }];
                self.d.l_in[idx] = [if row.lo.is_finite() { 1.0 } else { 0.0 }, if row.hi.is_finite() { 1.0 } else { 0.0 }];
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let v = self.v_soft(&self.w, j, k);
                let upper = self.soft[j][k].hi.is_finite();
                self.d.s_soft[j][k] = [v[0].max(1.0), if upper { v[1].max(1.0) } else { 0.0 }, v[2].max(1.0)];
                // multipliers that make the slack's stationarity `2 l2 e + l1 = sum lambda` hold
                // at the start: an exact (L1) penalty wants them near l1, not at 1
                let sides = if upper { 3.0 } else { 2.0 };
                let l = ((2.0 * self.soft[j][k].l2 * self.w.e[j][k] + self.soft[j][k].l1) / sides).max(1.0);
                self.d.l_soft[j][k] = [l, if upper { l } else { 0.0 }, l];
            }
        }
    }

    /// The complementarity `mu` and the number of inequalities.
    fn mu(&self, d: &Duals) -> (f64, usize) {
        let mut sum = 0.0;
        let mut m = 0;
        for (s, l) in d.s_in.iter().zip(&d.l_in) {
            for side in 0..2 {
                if s[side] > 0.0 {
                    sum += s[side] * l[side];
                    m += 1;
                }
            }
        }
        for (ss, ls) in d.s_soft.iter().zip(&d.l_soft) {
            for (s, l) in ss.iter().zip(ls) {
                for side in 0..3 {
                    if s[side] > 0.0 {
                        sum += s[side] * l[side];
                        m += 1;
                    }
                }
            }
        }
        (if m > 0 { sum / m as f64 } else { 0.0 }, m)
    }

    /// At the current point: the cost's gradient, every inequality's residual `v(w) - s`;
    /// returns the largest residual (the primal one).
    fn evaluate(&mut self) -> f64 {
        let n = self.n;
        let ni = self.inputs.len();
        for j in 0..=n {
            self.fx[j] = if j == n { self.q_terminal * self.w.x[j] } else { self.q * self.w.x[j] } + self.qx[j];
        }
        for j in 0..n {
            self.fu[j] = self.w.u[j].component_mul(&self.r) + self.qu[j];
        }
        let mut worst: f64 = 0.0;
        for j in 0..n {
            for i in 0..ni {
                let (vl, vu) = self.v_in(&self.w, j, i);
                let idx = j * ni + i;
                let s = self.d.s_in[idx];
                let r = [if s[0] > 0.0 { vl - s[0] } else { 0.0 }, if s[1] > 0.0 { vu - s[1] } else { 0.0 }];
                worst = worst.max(r[0].abs()).max(r[1].abs());
                self.r_in[idx] = r;
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let v = self.v_soft(&self.w, j, k);
                let s = self.d.s_soft[j][k];
                let r: [f64; 3] = std::array::from_fn(|side| if s[side] > 0.0 { v[side] - s[side] } else { 0.0 });
                worst = worst.max(r[0].abs()).max(r[1].abs()).max(r[2].abs());
                self.r_soft[j][k] = r;
            }
        }
        worst
    }

    /// `A_j' v` over `A_j`'s non-zeros.
    fn a_transpose_times(&self, j: usize, v: &SVector<f64, NX>) -> SVector<f64, NX> {
        mul_sparse(&v.transpose(), &self.a[j], &self.a_pattern).transpose()
    }

    /// The dual residual: with the costates chosen so that the states' stationarity holds, the
    /// largest violation of the inputs' and the slacks' stationarity, relative to the size of
    /// the gradient (at least 1).
    fn dual_residual(&mut self) -> f64 {
        let n = self.n;
        let mut worst: f64 = 0.0;
        let mut scale: f64 = 1.0;
        // gradient of the Lagrangian in x_j (without the dynamics' terms)
        for j in (1..=n).rev() {
            let mut g = self.fx[j];
            scale = scale.max(g.amax());
            for (k, r) in self.soft[j].iter().enumerate() {
                let l = self.d.l_soft[j][k];
                g -= r.c * (l[0] - l[1]);
                let ge = 2.0 * r.l2 * self.w.e[j][k] + r.l1 - (l[0] + l[1] + l[2]);
                worst = worst.max(ge.abs());
            }
            self.pi[j] = if j == n { -g } else { self.a_transpose_times(j, &self.pi[j + 1]) - g };
        }
        for j in 0..n {
            let mut g = self.fu[j];
            scale = scale.max(g.amax());
            for (i, row) in self.inputs.iter().enumerate() {
                let l = self.d.l_in[j * self.inputs.len() + i];
                g -= row.g * (l[0] - l[1]);
            }
            g -= mul(&self.pi[j + 1].transpose(), &self.b[j]).transpose();
            worst = worst.max(g.amax());
        }
        worst / scale
    }

    /// Stage Hessians and the factorisation for the current `Sigma` (the eliminated slacks'
    /// pivots kept for the solves). `false` on a non-positive pivot.
    fn factor(&mut self) -> bool {
        let n = self.n;
        for j in 0..=n {
            let qm = &mut self.q_mod[j];
            qm.copy_from(if j == n { &self.q_terminal } else { &self.q });
            for (k, r) in self.soft[j].iter().enumerate() {
                let (s, l) = (self.d.s_soft[j][k], self.d.l_soft[j][k]);
                let sig = [l[0] / s[0], if s[1] > 0.0 { l[1] / s[1] } else { 0.0 }, l[2] / s[2]];
                let de = 2.0 * r.l2 + sig[0] + sig[1] + sig[2];
                let cross = sig[0] - sig[1];
                let wk = sig[0] + sig[1] - cross * cross / de;
                // the rank-one term c c' wk over c's non-zeros (a state bound has one)
                let mut nz = [0usize; NX];
                let mut m = 0;
                for (i, v) in r.c.iter().enumerate() {
                    if *v != 0.0 {
                        nz[m] = i;
                        m += 1;
                    }
                }
                for &a in &nz[..m] {
                    for &b in &nz[..m] {
                        qm[(a, b)] += r.c[a] * r.c[b] * wk;
                    }
                }
                self.de_piv[j][k] = (de, cross);
            }
        }
        for j in 0..n {
            let mut rm = Matrix4::from_diagonal(&self.r);
            for (i, row) in self.inputs.iter().enumerate() {
                let idx = j * self.inputs.len() + i;
                let (s, l) = (self.d.s_in[idx], self.d.l_in[idx]);
                let sig = (if s[0] > 0.0 { l[0] / s[0] } else { 0.0 }) + (if s[1] > 0.0 { l[1] / s[1] } else { 0.0 });
                rm += row.g * row.g.transpose() * sig;
            }
            self.r_mod[j] = rm;
        }
        self.p[n].copy_from(&self.q_mod[n]);
        for j in (0..n).rev() {
            let (head, tail) = self.p.split_at_mut(j + 1);
            let p1 = &tail[0];
            let a = &self.a[j];
            let pb = mul(p1, &self.b[j]);
            let rb = self.r_mod[j] + mul(&pb.transpose(), &self.b[j]);
            // near the solution some Sigma entries reach 1e12 and round-off can cost the last
            // pivot: a relative 1e-12 on the diagonal restores it (the step changes by as much)
            let Some(l) = chol4(&rb).or_else(|| chol4(&(rb + Matrix4::identity() * (1e-12 * rb.diagonal().amax())))) else { return false };
            // Sb = (P B)' A over A's non-zeros; Y = L^-1 Sb, so Sb' Rb^-1 Sb = Y'Y and K = -L^-T Y
            let mut y = SMatrix::<f64, NU, NX>::zeros();
            for c in 0..NX {
                let mut col = Vector4::zeros();
                for &r in &self.a_pattern.rows[c][..self.a_pattern.count[c]] {
                    let arc = a[(r, c)];
                    for i in 0..NU {
                        col[i] += pb[(r, i)] * arc;
                    }
                }
                // forward substitution
                for i in 0..NU {
                    for k in 0..i {
                        col[i] -= l[(i, k)] * col[k];
                    }
                    col[i] /= l[(i, i)];
                }
                y.set_column(c, &col);
                // back substitution gives Rb^-1 Sb's column
                let mut kc = col;
                for i in (0..NU).rev() {
                    for k in i + 1..NU {
                        kc[i] -= l[(k, i)] * kc[k];
                    }
                    kc[i] /= l[(i, i)];
                }
                self.k_gain[j].set_column(c, &(-kc));
            }
            if j > 0 {
                let pa = mul_sparse(p1, a, &self.a_pattern);
                let pj = &mut head[j];
                for c1 in 0..NX {
                    for c2 in c1..NX {
                        let mut v = self.q_mod[j][(c1, c2)];
                        for &r in &self.a_pattern.rows[c1][..self.a_pattern.count[c1]] {
                            v += a[(r, c1)] * pa[(r, c2)];
                        }
                        for i in 0..NU {
                            v -= y[(i, c1)] * y[(i, c2)];
                        }
                        if !v.is_finite() {
                            return false;
                        }
                        pj[(c1, c2)] = v;
                        pj[(c2, c1)] = v;
                    }
                }
            }
            self.rb_chol[j] = l;
        }
        true
    }

    /// Gradients of the LQ subproblem for the targets `t` of the complementarity (per
    /// inequality: `t_i = sigma mu - dS dLambda`), then the direction `dw`, `dd`.
    fn direction(&mut self, sigma_mu: f64, corrector: bool) {
        let n = self.n;
        let ni = self.inputs.len();
        // gradients: grad f(w) - G' b, b_i = t_i / s_i - Sigma_i r_i (r_i = v_i(w) - s_i, cached)
        for j in 0..=n {
            let mut g = self.fx[j];
            for k in 0..self.soft[j].len() {
                let r = &self.soft[j][k];
                let res = self.r_soft[j][k];
                let (s, l) = (self.d.s_soft[j][k], self.d.l_soft[j][k]);
                let mut b = [0.0; 3];
                for side in 0..3 {
                    if s[side] > 0.0 {
                        let corr = if corrector { self.aff.s_soft[j][k][side] * self.aff.l_soft[j][k][side] } else { 0.0 };
                        b[side] = (sigma_mu - corr - l[side] * res[side]) / s[side];
                    }
                }
                let ge = 2.0 * r.l2 * self.w.e[j][k] + r.l1 - (b[0] + b[1] + b[2]);
                let (de, cross) = self.de_piv[j][k];
                g += r.c * (-(b[0] - b[1]) - cross * ge / de);
                // keep what the slack's own step needs
                self.dw.e[j][k] = ge;
            }
            self.gx[j] = g;
        }
        for j in 0..n {
            let mut g = self.fu[j];
            for (i, row) in self.inputs.iter().enumerate() {
                let idx = j * ni + i;
                let res = self.r_in[idx];
                let (s, l) = (self.d.s_in[idx], self.d.l_in[idx]);
                let mut b = [0.0; 2];
                for side in 0..2 {
                    if s[side] > 0.0 {
                        let corr = if corrector { self.aff.s_in[idx][side] * self.aff.l_in[idx][side] } else { 0.0 };
                        b[side] = (sigma_mu - corr - l[side] * res[side]) / s[side];
                    }
                }
                g -= row.g * (b[0] - b[1]);
            }
            self.gu[j] = g;
        }
        // backward: p_N = g_N; k_j = -Rb^-1 (g_u + B' p_(j+1)); p_j = g_x + A' (p + P B k)
        self.pv[n] = self.gx[n];
        for j in (0..n).rev() {
            let rhs = self.gu[j] + mul(&self.pv[j + 1].transpose(), &self.b[j]).transpose();
            let kf = -chol4_solve(&self.rb_chol[j], &rhs);
            self.k_ff[j] = kf;
            if j > 0 {
                let pbk = mul(&self.p[j + 1], &mul(&self.b[j], &kf));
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
        // the slacks' steps, then every inequality's ds and dlambda
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let (de, cross) = self.de_piv[j][k];
                let ge = self.dw.e[j][k];
                self.dw.e[j][k] = -(ge + cross * self.soft[j][k].c.dot(&self.dw.x[j])) / de;
            }
        }
        let dd = &mut self.dd;
        for j in 0..n {
            for (i, row) in self.inputs.iter().enumerate() {
                let idx = j * ni + i;
                let gdu = row.g.dot(&self.dw.u[j]);
                let dv = [gdu, -gdu];
                for side in 0..2 {
                    let (s, l) = (self.d.s_in[idx][side], self.d.l_in[idx][side]);
                    if s > 0.0 {
                        let ds = dv[side] + self.r_in[idx][side];
                        let corr = if corrector { self.aff.s_in[idx][side] * self.aff.l_in[idx][side] } else { 0.0 };
                        dd.s_in[idx][side] = ds;
                        dd.l_in[idx][side] = (sigma_mu - corr - l * ds) / s - l;
                    }
                }
            }
        }
        for j in 0..=n {
            for k in 0..self.soft[j].len() {
                let cdx = self.soft[j][k].c.dot(&self.dw.x[j]);
                let de = self.dw.e[j][k];
                let dv = [cdx + de, de - cdx, de];
                for side in 0..3 {
                    let (s, l) = (self.d.s_soft[j][k][side], self.d.l_soft[j][k][side]);
                    if s > 0.0 {
                        let ds = dv[side] + self.r_soft[j][k][side];
                        let corr = if corrector { self.aff.s_soft[j][k][side] * self.aff.l_soft[j][k][side] } else { 0.0 };
                        dd.s_soft[j][k][side] = ds;
                        dd.l_soft[j][k][side] = (sigma_mu - corr - l * ds) / s - l;
                    }
                }
            }
        }
    }

    /// Largest step in (0, 1] keeping `s + a ds` and `lambda + a dlambda` at least `(1 - tau)`
    /// of their values.
    fn step_length(&self, tau: f64) -> f64 {
        let mut a: f64 = 1.0;
        let limit = |a: &mut f64, v: f64, dv: f64| {
            if v > 0.0 && dv < 0.0 {
                *a = a.min(-tau * v / dv);
            }
        };
        for (idx, (s, l)) in self.d.s_in.iter().zip(&self.d.l_in).enumerate() {
            for side in 0..2 {
                if s[side] > 0.0 {
                    limit(&mut a, s[side], self.dd.s_in[idx][side]);
                    limit(&mut a, l[side], self.dd.l_in[idx][side]);
                }
            }
        }
        for j in 0..self.d.s_soft.len() {
            for k in 0..self.d.s_soft[j].len() {
                for side in 0..3 {
                    let (s, l) = (self.d.s_soft[j][k][side], self.d.l_soft[j][k][side]);
                    if s > 0.0 {
                        limit(&mut a, s, self.dd.s_soft[j][k][side]);
                        limit(&mut a, l, self.dd.l_soft[j][k][side]);
                    }
                }
            }
        }
        a
    }

    /// `mu` after a step of `alpha` along the current direction (the predictor's estimate).
    fn mu_after(&self, alpha: f64) -> f64 {
        let mut sum = 0.0;
        let mut m = 0usize;
        for (idx, (s, l)) in self.d.s_in.iter().zip(&self.d.l_in).enumerate() {
            for side in 0..2 {
                if s[side] > 0.0 {
                    sum += (s[side] + alpha * self.dd.s_in[idx][side]) * (l[side] + alpha * self.dd.l_in[idx][side]);
                    m += 1;
                }
            }
        }
        for j in 0..self.d.s_soft.len() {
            for k in 0..self.d.s_soft[j].len() {
                for side in 0..3 {
                    let (s, l) = (self.d.s_soft[j][k][side], self.d.l_soft[j][k][side]);
                    if s > 0.0 {
                        sum += (s + alpha * self.dd.s_soft[j][k][side]) * (l + alpha * self.dd.l_soft[j][k][side]);
                        m += 1;
                    }
                }
            }
        }
        if m > 0 {
            sum / m as f64
        } else {
            0.0
        }
    }

    fn take_step(&mut self, alpha: f64) {
        for j in 0..=self.n {
            self.w.x[j] += self.dw.x[j] * alpha;
            for k in 0..self.w.e[j].len() {
                self.w.e[j][k] += self.dw.e[j][k] * alpha;
            }
        }
        for j in 0..self.n {
            self.w.u[j] += self.dw.u[j] * alpha;
        }
        for (idx, s) in self.d.s_in.iter_mut().enumerate() {
            for side in 0..2 {
                if s[side] > 0.0 {
                    s[side] += alpha * self.dd.s_in[idx][side];
                    self.d.l_in[idx][side] += alpha * self.dd.l_in[idx][side];
                }
            }
        }
        for j in 0..self.d.s_soft.len() {
            for k in 0..self.d.s_soft[j].len() {
                for side in 0..3 {
                    if self.d.s_soft[j][k][side] > 0.0 {
                        self.d.s_soft[j][k][side] += alpha * self.dd.s_soft[j][k][side];
                        self.d.l_soft[j][k][side] += alpha * self.dd.l_soft[j][k][side];
                    }
                }
            }
        }
    }

    /// Solve the QP with the current data.
    pub fn solve(&mut self) -> Info {
        let mut info = Info { status: Status::MaxIterations, iterations: 0, objective: f64::NAN, mu: f64::NAN, primal: f64::NAN, dual: f64::NAN };
        if self.inputs.iter().any(|r| r.lo > r.hi || r.lo.is_nan() || r.hi.is_nan())
            || self.soft.iter().flatten().any(|r| r.lo.is_nan() || r.hi.is_nan() || r.lo == f64::INFINITY)
        {
            info.status = Status::Infeasible;
            return info;
        }
        self.initialise_warm();
        let mut warm = true;
        let data_scale = 1.0 + self.inputs.iter().flat_map(|r| [r.lo, r.hi]).filter(|v| v.is_finite()).fold(0.0, |a: f64, v| a.max(v.abs()));
        let tol = self.settings.tol;
        // the complementarity's tolerance, not below what round-off lets the iteration reach
        let mu_tol = (self.settings.mu_ratio * tol).max(MU_FLOOR.min(tol));
        for it in 0..self.settings.max_iter {
            let (mu, _) = self.mu(&self.d);
            let primal = self.evaluate();
            if !(mu.is_finite() && primal.is_finite()) {
                info = Info { iterations: it, mu, primal, ..info };
                info.status = Status::NumericalError;
                return info;
            }
            // the dual residual only matters once the other two are small (it costs a pass
            // over the stages)
            let loose = self.settings.tol_inaccurate;
            let dual = if mu <= loose && primal <= loose * data_scale { self.dual_residual() } else { f64::INFINITY };
            info = Info { iterations: it, mu, primal, dual, ..info };
            if dual.is_nan() {
                info.status = Status::NumericalError;
                return info;
            }
            if mu <= mu_tol && primal <= tol * data_scale && dual <= tol {
                info.status = Status::Solved;
                info.objective = self.objective();
                return info;
            }
            if !self.factor() {
                // a pivot lost to round-off near the solution: accept it when it is close
                info.status = if mu <= loose && primal <= loose * data_scale && dual <= loose { Status::AlmostSolved } else { Status::NumericalError };
                info.objective = self.objective();
                return info;
            }
            // predictor
            self.direction(0.0, false);
            let alpha_aff = self.step_length(1.0);
            if warm && alpha_aff < self.settings.restart_step {
                // the warm start is far from the central path: start again from the cold one
                warm = false;
                self.initialise_cold();
                info.iterations = it + 1;
                continue;
            }
            warm = false;
            let mu_aff = self.mu_after(alpha_aff);
            let sigma = if mu > 0.0 { (mu_aff / mu).clamp(0.0, 1.0).powi(3) } else { 0.0 };
            // Mehrotra's correction uses the full affine step's products
            std::mem::swap(&mut self.aff, &mut self.dd);
            self.direction(sigma * mu, true);
            let alpha = self.step_length(0.99);
            self.take_step(alpha);
            info.iterations = it + 1;
        }
        let (mu, _) = self.mu(&self.d);
        let primal = self.evaluate();
        let dual = self.dual_residual();
        info = Info { mu, primal, dual, ..info };
        let loose = self.settings.tol_inaccurate;
        info.status = if mu <= loose && primal <= loose * data_scale && dual <= loose {
            Status::AlmostSolved
        } else if mu <= loose && dual <= loose && primal > loose * data_scale {
            Status::Infeasible
        } else {
            Status::MaxIterations
        };
        info.objective = self.objective();
        info
    }
}
