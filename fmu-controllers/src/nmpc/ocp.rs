//! The optimal control problem of MODEL.md §7.2–§7.4 as one QP per SQP iteration, solved by the
//! stage-structured Riccati interior-point method ([`super::riccati`], the default) or by Clarabel
//! on the sparse form below (`qp_solver = 1`, the reference) (direct multiple shooting; the cost is quadratic in x and u, so the Gauss–Newton
//! Hessian is the exact one and `P` never changes). The state dimension `nx` is the model's
//! (12 for the Euler model, 13 for the quaternion model); the input is `u = [T, tau_x, tau_y, tau_z]`.
//!
//! Variables `z = [x_0 .. x_N | u_0 .. u_(N-1) | slacks]`. Constraints, Clarabel's `A z + s = b`:
//!
//! ```text
//! x_0 = x_meas                                                  (zero cone)
//! x_(j+1) - A_j x_j - B_j u_j = F(xb_j, ub_j) - A_j xb_j - B_j ub_j  (zero cone, linearised at xb, ub)
//! lo_k <= g_k . u_j <= hi_k                                     (hard input rows: box or general)
//! lo_jk - e_jk <= c_jk . x_j <= hi_jk + e_jk,   e_jk >= 0       (soft state rows, one slack each)
//! ```
//!
//! Cost `sum_(j<N) |M x_j - y_j|²_W + |u_j - u_ref,j|²_R + |M x_N - y_N|²_WN + sum (l1 e + l2 e²)`
//! (the slack penalties `l1, l2` per soft row; NMPC: `M = I`, `y = r`; PSMC: `M` maps the state to
//! the sliding variables).
//!
//! The sparsity pattern is built once: `A_j, B_j` carry only the model's structural non-zeros
//! (`Layout::a_pattern`, `b_pattern`, tested against the Jacobians in each model's tests), and a
//! soft row carries the non-zeros of its `c` (which a caller may rewrite per stage, e.g. an
//! obstacle's tangent plane, with `set_soft_row`). Every solve writes the new values, `b` and `q`
//! in place (`update_A`, `update_b`, `update_q`), with presolve off so that Clarabel allows it.
//! Nothing here allocates after `new`.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, SMatrix, SVector, Vector4};

use super::kernels::mul;
use super::riccati::{self, Riccati};

pub const NU: usize = 4;
pub type U = Vector4<f64>;

/// A hard input row `lo <= g . u <= hi`.
#[derive(Clone, Copy, Debug)]
pub struct InputRow {
    pub g: U,
    pub lo: f64,
    pub hi: f64,
}

/// A soft state row `c . x_j` in `[lo_j, hi_j]` (bounds set per solve), on stages `1..=N`
/// (`terminal_only`: on `N` alone). The non-zeros of `c` fix the row's pattern.
#[derive(Clone, Debug)]
pub struct SoftRow {
    pub c: Vec<f64>,
    pub terminal_only: bool,
    /// Only `lo <= c . x_j` (no upper side: one row less, e.g. an obstacle's half-space).
    pub lower_only: bool,
    /// Slack penalties of this row: linear and quadratic.
    pub l1: f64,
    pub l2: f64,
}

impl SoftRow {
    /// The row `x[i]` in bounds.
    pub fn state(nx: usize, i: usize, l1: f64, l2: f64) -> SoftRow {
        let mut c = vec![0.0; nx];
        c[i] = 1.0;
        SoftRow { c, terminal_only: false, lower_only: false, l1, l2 }
    }
}

#[derive(Clone, Debug)]
pub struct Layout {
    pub nx: usize,
    pub horizon: usize,
    /// Output map `M` (ny x nx) of the state cost.
    pub m: DMatrix<f64>,
    pub w: DMatrix<f64>,
    pub w_terminal: DMatrix<f64>,
    pub r: U,
    /// Structural non-zeros of the discrete Jacobians `A_j` (nx x nx) and `B_j` (nx x NU).
    pub a_pattern: DMatrix<bool>,
    pub b_pattern: DMatrix<bool>,
    pub inputs: Vec<InputRow>,
    pub soft: Vec<SoftRow>,
    pub max_qp_iter: u32,
    /// Wall-time budget per QP in seconds, both backends (0: none, the default; a budget makes
    /// the result depend on the machine's speed).
    pub qp_time_limit: f64,
    /// The QP solver's tolerance (both backends: complementarity, primal and dual residuals).
    pub qp_tol: f64,
    /// The Riccati solver's warm-start complementarity ([`riccati::Settings::mu0`]): the
    /// controllers choose it (see their `WARM_MU0`).
    pub warm_mu0: f64,
    pub solver: QpSolver,
}

/// The KKT point of an active set ([`Ocp::active_set_point`]) and how far it is from being the
/// QP's solution: its largest constraint violation, and its most negative multiplier of an
/// inequality row relative to the largest multiplier (both 0 for the exact solution).
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveSetPoint {
    pub z: Vec<f64>,
    pub violation: f64,
    pub negative_multiplier: f64,
}

/// How one QP ended (the backends' statuses, the reason kept).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpStatus {
    Solved = 0,
    /// Solved to reduced accuracy.
    Inaccurate = 1,
    /// The iteration limit came first.
    MaxIterations = 2,
    /// The hard rows cannot all hold (the soft rows never make a QP infeasible).
    Infeasible = 3,
    /// A non-positive pivot, insufficient progress, a non-finite value in the solution.
    NumericalError = 4,
    /// The data cannot be solved as given: a Jacobian entry outside the declared pattern, a
    /// solver that cannot be built.
    InvalidData = 5,
    /// A failure forced by a test of the fallback.
    Forced = 6,
    /// The time budget (`qp_time_limit`) ran out first.
    MaxTime = 7,
}

impl QpStatus {
    /// A solution the controller may apply.
    pub fn ok(self) -> bool {
        matches!(self, QpStatus::Solved | QpStatus::Inaccurate)
    }
}

/// Which QP solver an OCP uses (the FMUs' `qp_solver`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum QpSolver {
    /// The stage-structured interior-point method of [`super::riccati`] (the default).
    #[default]
    Riccati,
    /// Clarabel on the sparse KKT system (the reference backend).
    Clarabel,
}

/// The Riccati backend for the state dimensions of the models (fixed-size kernels).
#[derive(Clone, Debug)]
enum Structured {
    N12(Box<Riccati<12>>),
    N13(Box<Riccati<13>>),
}

/// Run `$body` with `$r` bound to the Riccati solver of `$s` (any state dimension).
macro_rules! with_riccati {
    ($s:expr, $r:ident => $body:expr) => {
        match $s {
            Structured::N12($r) => $body,
            Structured::N13($r) => $body,
        }
    };
}

/// A soft row on one stage: its stage, row template, slack column and where its coefficients
/// sit in `A` (`nz[nz_start..nz_start + count]` pairs of (state index, nz index of the upper
/// row); the lower row's entry follows each upper one).
#[derive(Clone, Copy, Debug)]
struct SoftSlot {
    stage: usize,
    /// Index of the row template in `Layout::soft`.
    row: usize,
    /// Its first constraint row (the upper side, then the lower; the lower alone if one-sided).
    base: usize,
    two_sided: bool,
    slack: usize,
    nz_start: usize,
    nz_count: usize,
}

/// What an entry of the constraint matrix is, when it is assembled: a constant, or an entry
/// that the in-place setters rewrite (its place in `pos_a`, `pos_b` or `slot_nz`).
#[derive(Clone, Copy, Debug)]
enum Entry {
    Constant,
    /// `-A_j[r, c]` at `(j nx + r) nx + c`.
    A(usize),
    /// `-B_j[r, c]` at `(j nx + r) NU + c`.
    B(usize),
    /// A soft row's coefficient, upper and lower side (index into `slot_nz`).
    SoftUpper(usize),
    SoftLower(usize),
}

pub struct Ocp {
    pub layout: Layout,
    nx: usize,
    ny: usize,
    x_col: usize,
    u_col: usize,
    e_col: usize,
    slots: Vec<SoftSlot>,
    /// (state index, nz index of the upper row's entry, nz index of the lower row's entry)
    slot_nz: Vec<(usize, usize, usize)>,
    row_dyn: usize,
    a: CscMatrix<f64>,
    /// nz index of -A_j[r, c] at [(j * nx + r) * nx + c] and of -B_j[r, c] at
    /// [(j * nx + r) * NU + c]; `usize::MAX` outside the pattern.
    pos_a: Vec<usize>,
    pos_b: Vec<usize>,
    /// The entries of `A_j` and `B_j` (column-major) outside the declared patterns.
    off_pattern: (Vec<usize>, Vec<usize>),
    b: Vec<f64>,
    q: Vec<f64>,
    /// `-2 M' W` and `-2 M' W_N` (nx x ny), for the linear cost term.
    grad: DMatrix<f64>,
    grad_terminal: DMatrix<f64>,
    /// P's state-block entries: (nz index, row, column, terminal stage) and scratch for
    /// `set_output_map`.
    p_state: Vec<(usize, usize, usize, bool)>,
    scratch_wm: DMatrix<f64>,
    scratch_p: DMatrix<f64>,
    p_changed: bool,
    p_mask: DMatrix<bool>,
    solver: Option<DefaultSolver<f64>>,
    p: CscMatrix<f64>,
    cones: Vec<SupportedConeT<f64>>,
    pattern_violation: bool,
    /// The Riccati backend's copy of the data (when it is the solver) and where each soft slot
    /// sits in its stage's list.
    structured: Option<Structured>,
    slot_in_stage: Vec<usize>,
    /// Clarabel's tolerances (the layout's `qp_tol`).
    clarabel_tol: f64,
    /// The last solution.
    pub z: Vec<f64>,
    pub iterations: u32,
    pub objective: f64,
}

/// How a Clarabel solve ended, as our status (its reason kept: infeasible, iteration or time
/// budget, numerical trouble).
fn clarabel_status(s: SolverStatus) -> QpStatus {
    match s {
        SolverStatus::Solved => QpStatus::Solved,
        SolverStatus::AlmostSolved => QpStatus::Inaccurate,
        SolverStatus::MaxIterations => QpStatus::MaxIterations,
        SolverStatus::MaxTime => QpStatus::MaxTime,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible | SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
            QpStatus::Infeasible
        }
        _ => QpStatus::NumericalError,
    }
}

impl Layout {
    /// The QP's time budget in seconds (infinite without one).
    fn time_limit(&self) -> f64 {
        if self.qp_time_limit > 0.0 {
            self.qp_time_limit
        } else {
            f64::INFINITY
        }
    }
}

/// Clarabel's settings: presolve off (so that the data can be updated in place; the
/// equilibration computed at the first solve is kept for the later ones), iterative refinement
/// off (about halves the solve time here), tolerances 1e-6. Without equilibration the PSMC
/// problem (weights up to 71² on the sliding variables) stalls with "insufficient progress".
fn settings(max_iter: u32, tol: f64, time_limit: f64) -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        equilibrate_enable: true,
        iterative_refinement_enable: tol < 1e-6,
        tol_gap_abs: tol,
        tol_gap_rel: tol,
        tol_feas: tol,
        max_iter,
        time_limit,
        ..DefaultSettings::default()
    }
}

impl Ocp {
    pub fn new(layout: Layout) -> Result<Ocp, String> {
        let n = layout.horizon;
        let nx = layout.nx;
        if n == 0 {
            return Err("horizon must be at least 1".into());
        }
        let ny = layout.m.nrows();
        if layout.m.ncols() != nx || layout.w.shape() != (ny, ny) || layout.w_terminal.shape() != (ny, ny) {
            return Err("cost matrices have inconsistent sizes".into());
        }
        if layout.a_pattern.shape() != (nx, nx) || layout.b_pattern.shape() != (nx, NU) {
            return Err("Jacobian patterns have inconsistent sizes".into());
        }
        if let Some(s) = layout.soft.iter().find(|s| s.c.len() != nx) {
            return Err(format!("a soft row has {} coefficients, the state has {nx}", s.c.len()));
        }
        let x_col = 0;
        let u_col = (n + 1) * nx;
        let e_col = u_col + n * NU;
        let mut slots = Vec::new();
        for j in 1..=n {
            for (k, s) in layout.soft.iter().enumerate() {
                if !s.terminal_only || j == n {
                    let slack = e_col + slots.len();
                    slots.push(SoftSlot { stage: j, row: k, base: 0, two_sided: !s.lower_only, slack, nz_start: 0, nz_count: 0 });
                }
            }
        }
        let ne = slots.len();
        let n_var = e_col + ne;
        let row_dyn = nx;
        let row_in = nx * (n + 1);
        let row_soft = row_in + 2 * layout.inputs.len() * n;
        let mut next_row = row_soft;
        for slot in slots.iter_mut() {
            slot.base = next_row;
            next_row += 1 + slot.two_sided as usize;
        }
        let row_e = next_row;
        let n_row = row_e + ne;
        // triplets (row, col, value, what the entry is); updated entries remember their place
        let mut trip: Vec<(usize, usize, f64, Entry)> = Vec::new();
        for c in 0..nx {
            trip.push((c, x_col + c, 1.0, Entry::Constant));
        }
        for j in 0..n {
            for r in 0..nx {
                let row = row_dyn + j * nx + r;
                trip.push((row, x_col + (j + 1) * nx + r, 1.0, Entry::Constant));
                for c in 0..nx {
                    if layout.a_pattern[(r, c)] {
                        trip.push((row, x_col + j * nx + c, 0.0, Entry::A((j * nx + r) * nx + c)));
                    }
                }
                for c in 0..NU {
                    if layout.b_pattern[(r, c)] {
                        trip.push((row, u_col + j * NU + c, 0.0, Entry::B((j * nx + r) * NU + c)));
                    }
                }
            }
        }
        for j in 0..n {
            for (k, g) in layout.inputs.iter().enumerate() {
                let row = row_in + 2 * (j * layout.inputs.len() + k);
                for c in 0..NU {
                    if g.g[c] != 0.0 {
                        trip.push((row, u_col + j * NU + c, g.g[c], Entry::Constant));
                        trip.push((row + 1, u_col + j * NU + c, -g.g[c], Entry::Constant));
                    }
                }
            }
        }
        let mut slot_nz = Vec::new();
        for slot in slots.iter_mut() {
            let c = &layout.soft[slot.row].c;
            let lower = slot.base + slot.two_sided as usize;
            slot.nz_start = slot_nz.len();
            for s in 0..nx {
                if c[s] != 0.0 {
                    if slot.two_sided {
                        trip.push((slot.base, x_col + slot.stage * nx + s, c[s], Entry::SoftUpper(slot_nz.len())));
                    }
                    trip.push((lower, x_col + slot.stage * nx + s, -c[s], Entry::SoftLower(slot_nz.len())));
                    slot_nz.push((s, usize::MAX, 0));
                }
            }
            slot.nz_count = slot_nz.len() - slot.nz_start;
            if slot.two_sided {
                trip.push((slot.base, slot.slack, -1.0, Entry::Constant));
            }
            trip.push((lower, slot.slack, -1.0, Entry::Constant));
        }
        for e in 0..ne {
            trip.push((row_e + e, e_col + e, -1.0, Entry::Constant));
        }
        trip.sort_by_key(|t| (t.1, t.0));
        let mut colptr = vec![0usize; n_var + 1];
        let mut rowval = Vec::with_capacity(trip.len());
        let mut nzval = Vec::with_capacity(trip.len());
        let mut pos_a = vec![usize::MAX; n * nx * nx];
        let mut pos_b = vec![usize::MAX; n * nx * NU];
        for (i, &(r, c, v, entry)) in trip.iter().enumerate() {
            colptr[c + 1] += 1;
            rowval.push(r);
            nzval.push(v);
            match entry {
                Entry::A(k) => pos_a[k] = i,
                Entry::B(k) => pos_b[k] = i,
                Entry::SoftUpper(k) => slot_nz[k].1 = i,
                Entry::SoftLower(k) => slot_nz[k].2 = i,
                Entry::Constant => {}
            }
        }
        for c in 0..n_var {
            colptr[c + 1] += colptr[c];
        }
        let a = CscMatrix::new(n_row, n_var, colptr, rowval, nzval);
        // P: upper triangle of blockdiag(2 M'WM, ..., 2 M'WN M, 2R, ..., 2 l2 I); the state
        // blocks' pattern is that of |M|'|W||M| (no cancellation), so that `set_output_map` can
        // write any M of the same pattern
        let mtwm = 2.0 * layout.m.transpose() * &layout.w * &layout.m;
        let mtwnm = 2.0 * layout.m.transpose() * &layout.w_terminal * &layout.m;
        let (ma, wa, wna) = (layout.m.abs(), layout.w.abs(), layout.w_terminal.abs());
        let structural = ma.transpose() * (&wa + &wna) * &ma;
        let mut pc = vec![0usize; n_var + 1];
        let mut pr = Vec::new();
        let mut pv = Vec::new();
        let mut p_state = Vec::new();
        for col in 0..n_var {
            if col < u_col {
                let j = col / nx;
                let c = col % nx;
                let blk = if j == n { &mtwnm } else { &mtwm };
                for r in 0..=c {
                    if structural[(r, c)] != 0.0 || r == c {
                        p_state.push((pr.len(), r, c, j == n));
                        pr.push(j * nx + r);
                        pv.push(blk[(r, c)]);
                    }
                }
            } else if col < e_col {
                pr.push(col);
                pv.push(2.0 * layout.r[(col - u_col) % NU]);
            } else {
                pr.push(col);
                pv.push(2.0 * layout.soft[slots[col - e_col].row].l2);
            }
            pc[col + 1] = pr.len();
        }
        let p = CscMatrix::new(n_var, n_var, pc, pr, pv);
        let mut b = vec![0.0; n_row];
        for j in 0..n {
            for (k, g) in layout.inputs.iter().enumerate() {
                let row = row_in + 2 * (j * layout.inputs.len() + k);
                b[row] = g.hi;
                b[row + 1] = -g.lo;
            }
        }
        let mut q = vec![0.0; n_var];
        for (e, slot) in slots.iter().enumerate() {
            q[e_col + e] = layout.soft[slot.row].l1;
        }
        let grad = -2.0 * layout.m.transpose() * &layout.w;
        let grad_terminal = -2.0 * layout.m.transpose() * &layout.w_terminal;
        let cones = vec![SupportedConeT::ZeroConeT(nx * (n + 1)), SupportedConeT::NonnegativeConeT(n_row - nx * (n + 1))];
        let mut slot_in_stage = Vec::with_capacity(slots.len());
        for (i, slot) in slots.iter().enumerate() {
            slot_in_stage.push(slots[..i].iter().filter(|o| o.stage == slot.stage).count());
        }
        let clarabel_tol = layout.qp_tol;
        let off_pattern =
            ((0..nx * nx).filter(|k| !layout.a_pattern[(k % nx, k / nx)]).collect(), (0..nx * NU).filter(|k| !layout.b_pattern[(k % nx, k / nx)]).collect());
        let structured = match layout.solver {
            QpSolver::Clarabel => None,
            QpSolver::Riccati => Some(Self::structured(&layout, &slots, &mtwm, &mtwnm)?),
        };
        Ok(Ocp {
            layout,
            nx,
            ny,
            x_col,
            u_col,
            e_col,
            slots,
            slot_nz,
            row_dyn,
            a,
            pos_a,
            pos_b,
            off_pattern,
            b,
            q,
            grad,
            grad_terminal,
            p_state,
            scratch_wm: DMatrix::zeros(ny, nx),
            scratch_p: DMatrix::zeros(nx, nx),
            p_changed: false,
            p_mask: DMatrix::from_fn(nx, nx, |r, c| structural[(r, c)] != 0.0 || r == c),
            solver: None,
            p,
            cones,
            pattern_violation: false,
            structured,
            slot_in_stage,
            clarabel_tol,
            z: vec![0.0; n_var],
            iterations: 0,
            objective: 0.0,
        })
    }

    /// The Riccati backend for `layout` (its input rows, the soft rows per stage in the slots'
    /// order, the state Hessians).
    fn structured(layout: &Layout, slots: &[SoftSlot], mtwm: &DMatrix<f64>, mtwnm: &DMatrix<f64>) -> Result<Structured, String> {
        fn build<const NX: usize>(layout: &Layout, slots: &[SoftSlot], mtwm: &DMatrix<f64>, mtwnm: &DMatrix<f64>) -> Result<Box<Riccati<NX>>, String> {
            let n = layout.horizon;
            let inputs = layout.inputs.iter().map(|g| riccati::InputRow { g: g.g, lo: g.lo, hi: g.hi }).collect();
            let mut soft: Vec<Vec<riccati::SoftRow<NX>>> = vec![Vec::new(); n + 1];
            for slot in slots {
                let row = &layout.soft[slot.row];
                let hi = if row.lower_only { f64::INFINITY } else { 0.0 };
                soft[slot.stage].push(riccati::SoftRow { c: SVector::from_column_slice(&row.c), lo: 0.0, hi, l1: row.l1, l2: row.l2 });
            }
            let settings = riccati::Settings {
                max_iter: layout.max_qp_iter.max(1),
                tol: layout.qp_tol,
                tol_inaccurate: (100.0 * layout.qp_tol).max(1e-5),
                mu0: layout.warm_mu0,
                time_limit: layout.time_limit(),
                ..Default::default()
            };
            let mut r = Riccati::<NX>::new(n, inputs, soft, settings)?;
            r.q = SMatrix::from_column_slice(mtwm.as_slice());
            r.q_terminal = SMatrix::from_column_slice(mtwnm.as_slice());
            r.r = layout.r * 2.0;
            r.set_a_pattern(|row, col| layout.a_pattern[(row, col)]);
            Ok(Box::new(r))
        }
        match layout.nx {
            12 => Ok(Structured::N12(build::<12>(layout, slots, mtwm, mtwnm)?)),
            13 => Ok(Structured::N13(build::<13>(layout, slots, mtwm, mtwnm)?)),
            nx => Err(format!("the Riccati QP solver has kernels for 12 and 13 states, not {nx} (use qp_solver = Clarabel)")),
        }
    }

    /// Write the linearisation of stage `j`: `x_(j+1) = f + A (x - xb) + B (u - ub)`, with `a`
    /// (nx x nx) and `bm` (nx x NU) column-major. A non-zero outside the declared pattern makes
    /// the next solve fail (it would be dropped otherwise).
    pub fn set_dynamics(&mut self, j: usize, f: &[f64], a: &[f64], bm: &[f64], xb: &[f64], ub: &[f64]) {
        let nx = self.nx;
        // the entries outside the declared pattern must be zero
        self.pattern_violation |= self.off_pattern.0.iter().any(|&k| a[k] != 0.0) || self.off_pattern.1.iter().any(|&k| bm[k] != 0.0);
        let rows = self.row_dyn + j * nx..self.row_dyn + (j + 1) * nx;
        if let Some(st) = &mut self.structured {
            // the Riccati backend's stage; Clarabel's copy of the Jacobians is written only
            // when a cross-check asks for it ([`Ocp::clarabel_a`])
            let b = &mut self.b[rows];
            with_riccati!(st, q => {
                q.a[j] = SMatrix::from_column_slice(a);
                q.b[j] = SMatrix::from_column_slice(bm);
                q.u_start[j] = Vector4::from_column_slice(ub);
                let c = SVector::from_column_slice(f) - mul(&q.a[j], &SVector::from_column_slice(xb)) - mul(&q.b[j], &Vector4::from_column_slice(ub));
                q.c[j] = c;
                b.copy_from_slice(c.as_slice());
            });
            return;
        }
        self.write_jacobians(j, a, bm);
        for r in 0..nx {
            let mut c0 = f[r];
            for c in 0..nx {
                c0 -= a[c * nx + r] * xb[c];
            }
            for c in 0..NU {
                c0 -= bm[c * nx + r] * ub[c];
            }
            self.b[self.row_dyn + j * nx + r] = c0;
        }
    }

    /// Write `-A_j`, `-B_j` (column-major, within the pattern) into Clarabel's matrix `a`.
    fn write_jacobians_into(a: &mut CscMatrix<f64>, (pos_a, pos_b): (&[usize], &[usize]), nx: usize, j: usize, aj: &[f64], bj: &[f64]) {
        for r in 0..nx {
            for c in 0..nx {
                if let p @ 0..usize::MAX = pos_a[(j * nx + r) * nx + c] {
                    a.nzval[p] = -aj[c * nx + r];
                }
            }
            for c in 0..NU {
                if let p @ 0..usize::MAX = pos_b[(j * nx + r) * NU + c] {
                    a.nzval[p] = -bj[c * nx + r];
                }
            }
        }
    }

    fn write_jacobians(&mut self, j: usize, aj: &[f64], bj: &[f64]) {
        Self::write_jacobians_into(&mut self.a, (&self.pos_a, &self.pos_b), self.nx, j, aj, bj);
    }

    pub fn set_initial_state(&mut self, x0: &[f64]) {
        self.b[..self.nx].copy_from_slice(&x0[..self.nx]);
        if let Some(st) = &mut self.structured {
            with_riccati!(st, q => q.x0.copy_from_slice(&x0[..q.x0.len()]));
        }
    }

    /// Stage cost target `y_j` (its first ny entries are used) for `j = 0..=N`.
    pub fn set_target(&mut self, j: usize, y: &[f64]) {
        let g = if j == self.layout.horizon { &self.grad_terminal } else { &self.grad };
        // q_j = g y by columns of g (contiguous), each entry summed in the order of i
        let (nx, start) = (self.nx, self.x_col + j * self.nx);
        let q = &mut self.q[start..start + nx];
        q.fill(0.0);
        for (i, col) in g.as_slice().chunks_exact(nx).take(self.ny).enumerate() {
            let yi = y[i];
            for (qc, gc) in q.iter_mut().zip(col) {
                *qc += gc * yi;
            }
        }
        if let Some(st) = &mut self.structured {
            let q_lin = &self.q[self.x_col + j * self.nx..self.x_col + (j + 1) * self.nx];
            with_riccati!(st, q => q.qx[j].copy_from_slice(q_lin));
        }
    }

    /// Replace the output map `M` of the state cost (same shape, non-zeros within the pattern
    /// of the one the problem was built with): updates `P` and the linear-term map in place.
    /// Call before `set_target`.
    pub fn set_output_map(&mut self, m: &DMatrix<f64>) -> Result<(), String> {
        if m.shape() != self.layout.m.shape() {
            return Err(format!("output map is {:?}, the problem has {:?}", m.shape(), self.layout.m.shape()));
        }
        self.layout.m.copy_from(m);
        for terminal in [false, true] {
            let w = if terminal { &self.layout.w_terminal } else { &self.layout.w };
            // plain loops: nalgebra's gemm on dynamic matrices allocates packing buffers
            let (ny, nx, m) = (self.ny, self.nx, &self.layout.m);
            for i in 0..ny {
                for c in 0..nx {
                    self.scratch_wm[(i, c)] = (0..ny).map(|k| w[(i, k)] * m[(k, c)]).sum();
                }
            }
            for r in 0..nx {
                for c in 0..nx {
                    self.scratch_p[(r, c)] = 2.0 * (0..ny).map(|k| m[(k, r)] * self.scratch_wm[(k, c)]).sum::<f64>();
                }
            }
            let g = if terminal { &mut self.grad_terminal } else { &mut self.grad };
            for c in 0..nx {
                for i in 0..ny {
                    g[(c, i)] = -2.0 * (0..ny).map(|k| m[(k, c)] * w[(k, i)]).sum::<f64>();
                }
            }
            for &(k, r, c, t) in &self.p_state {
                if t == terminal {
                    self.p.nzval[k] = self.scratch_p[(r, c)];
                }
            }
            // the Riccati backend takes the same blocks, whole
            if let Some(st) = &mut self.structured {
                let p = &self.scratch_p;
                with_riccati!(st, q => {
                    let target = if terminal { &mut q.q_terminal } else { &mut q.q };
                    target.copy_from_slice(p.as_slice());
                });
            }
        }
        // an entry outside the pattern would be lost: check that every dropped one is zero
        for c in 0..self.nx {
            for r in 0..=c {
                if self.scratch_p[(r, c)] != 0.0 && !self.p_mask[(r, c)] {
                    self.pattern_violation = true;
                }
            }
        }
        self.p_changed = true;
        Ok(())
    }

    /// Input reference `u_ref,j` for `j < N`.
    pub fn set_input_reference(&mut self, j: usize, u_ref: &U) {
        for c in 0..NU {
            self.q[self.u_col + j * NU + c] = -2.0 * self.layout.r[c] * u_ref[c];
        }
        if let Some(st) = &mut self.structured {
            let r = self.layout.r;
            with_riccati!(st, q => q.qu[j] = -2.0 * r.component_mul(u_ref));
        }
    }

    /// Bounds of the soft rows: `bounds(stage, soft index) -> (lo, hi)`.
    pub fn set_soft_bounds(&mut self, mut bounds: impl FnMut(usize, usize) -> (f64, f64)) {
        for (i, slot) in self.slots.iter().enumerate() {
            let (lo, hi) = bounds(slot.stage, slot.row);
            Self::write_bounds(&mut self.b, slot, lo, hi);
            if let Some(st) = &mut self.structured {
                let k = self.slot_in_stage[i];
                with_riccati!(st, q => {
                    let row = &mut q.soft[slot.stage][k];
                    row.lo = lo;
                    if slot.two_sided {
                        row.hi = hi;
                    }
                });
            }
        }
    }

    fn write_bounds(b: &mut [f64], slot: &SoftSlot, lo: f64, hi: f64) {
        if slot.two_sided {
            b[slot.base] = hi;
            b[slot.base + 1] = -lo;
        } else {
            b[slot.base] = -lo;
        }
    }

    /// Rewrite the coefficients of soft row `k` on `stage` (`c(state index)`, called for the
    /// row's pattern entries only) and its bounds (`hi` is ignored for a one-sided row).
    pub fn set_soft_row(&mut self, stage: usize, k: usize, c: impl Fn(usize) -> f64, lo: f64, hi: f64) {
        let per_stage = self.layout.soft.iter().filter(|s| !s.terminal_only).count();
        // slots are stage-major; find this one by a short scan from the stage's first slot
        let start = (stage - 1) * per_stage;
        let Some(i) = (start..self.slots.len()).find(|&i| self.slots[i].stage == stage && self.slots[i].row == k) else { return };
        let slot = self.slots[i];
        for &(s, up, low) in &self.slot_nz[slot.nz_start..slot.nz_start + slot.nz_count] {
            let v = c(s);
            if up != usize::MAX {
                self.a.nzval[up] = v;
            }
            self.a.nzval[low] = -v;
        }
        Self::write_bounds(&mut self.b, &slot, lo, hi);
        if let Some(st) = &mut self.structured {
            let kk = self.slot_in_stage[i];
            let nz = &self.slot_nz[slot.nz_start..slot.nz_start + slot.nz_count];
            with_riccati!(st, q => {
                let row = &mut q.soft[stage][kk];
                for &(s, _, _) in nz {
                    row.c[s] = c(s);
                }
                row.lo = lo;
                if slot.two_sided {
                    row.hi = hi;
                }
            });
        }
    }

    /// Solve the QP with the current data.
    pub fn solve(&mut self) -> QpStatus {
        if std::mem::take(&mut self.pattern_violation) {
            return QpStatus::InvalidData;
        }
        if self.structured.is_some() {
            return self.solve_riccati();
        }
        let ok = match &mut self.solver {
            Some(s) => {
                (!self.p_changed || s.update_P(&self.p.nzval).is_ok())
                    && s.update_A(&self.a.nzval).is_ok()
                    && s.update_b(&self.b).is_ok()
                    && s.update_q(&self.q).is_ok()
            }
            None => false,
        };
        if !ok {
            match DefaultSolver::new(
                &self.p,
                &self.q,
                &self.a,
                &self.b,
                &self.cones,
                settings(self.layout.max_qp_iter, self.clarabel_tol, self.layout.time_limit()),
            ) {
                Ok(s) => self.solver = Some(s),
                Err(_) => return QpStatus::InvalidData,
            }
        }
        self.p_changed = false;
        let Some(s) = self.solver.as_mut() else { return QpStatus::InvalidData };
        s.solve();
        let sol = &s.solution;
        self.iterations = sol.iterations;
        self.objective = sol.obj_val;
        let status = clarabel_status(sol.status);
        if status.ok() {
            if sol.x.iter().any(|v| !v.is_finite()) {
                return QpStatus::NumericalError;
            }
            self.z.copy_from_slice(&sol.x);
        }
        status
    }

    /// The Riccati backend's solve: its solution copied into `z` (the layout Clarabel uses).
    fn solve_riccati(&mut self) -> QpStatus {
        let Some(st) = &mut self.structured else { return QpStatus::InvalidData };
        let (n, nx) = (self.layout.horizon, self.nx);
        let (x_col, u_col, e_col) = (self.x_col, self.u_col, self.e_col);
        let (z, slots, in_stage) = (&mut self.z, &self.slots, &self.slot_in_stage);
        let info = with_riccati!(st, q => {
            let info = q.solve();
            if matches!(info.status, riccati::Status::Solved | riccati::Status::AlmostSolved) {
                for j in 0..=n {
                    z[x_col + j * nx..x_col + (j + 1) * nx].copy_from_slice(q.x(j).as_slice());
                }
                for j in 0..n {
                    z[u_col + j * NU..u_col + (j + 1) * NU].copy_from_slice(q.u(j).as_slice());
                }
                for (i, slot) in slots.iter().enumerate() {
                    z[e_col + i] = q.e(slot.stage, in_stage[i]);
                }
            }
            info
        });
        self.iterations = info.iterations;
        self.objective = info.objective;
        let status = match info.status {
            riccati::Status::Solved => QpStatus::Solved,
            riccati::Status::AlmostSolved => QpStatus::Inaccurate,
            riccati::Status::MaxIterations => QpStatus::MaxIterations,
            riccati::Status::MaxTime => QpStatus::MaxTime,
            riccati::Status::Infeasible => QpStatus::Infeasible,
            riccati::Status::NumericalError => QpStatus::NumericalError,
        };
        if status.ok() && self.z.iter().any(|v| !v.is_finite()) {
            return QpStatus::NumericalError;
        }
        status
    }

    /// The tolerance of either backend (the Riccati solver's `tol`, Clarabel's gap and
    /// feasibility tolerances).
    pub fn set_tolerance(&mut self, tol: f64) {
        self.clarabel_tol = tol;
        self.solver = None;
        if let Some(st) = &mut self.structured {
            with_riccati!(st, q => q.settings.tol = tol);
        }
    }

    /// The multipliers of the last solve with the Riccati backend (empty with Clarabel): the
    /// plan keeps them for the next step's warm start ([`riccati::Riccati::multipliers`]).
    pub fn multipliers(&self) -> &[f64] {
        match &self.structured {
            Some(st) => with_riccati!(st, q => q.multipliers()),
            None => &[],
        }
    }

    /// Warm-start the Riccati backend from an earlier solve's multipliers, one stage behind
    /// when `shifted` ([`riccati::Riccati::set_prior`]; ignored by Clarabel and when `l` does
    /// not fit the layout).
    pub fn set_prior_multipliers(&mut self, l: &[f64], shifted: bool) {
        if let Some(st) = &mut self.structured {
            with_riccati!(st, q => q.set_prior(l, shifted));
        }
    }

    /// Both versions of the Riccati solve (the x86-64 baseline's and AVX2's) on copies of this
    /// QP ([`Riccati::both_versions`]); `None` with Clarabel.
    #[cfg(all(test, target_arch = "x86_64"))]
    pub fn riccati_versions(&self) -> Option<[(riccati::Status, u32, Vec<u64>); 2]> {
        self.structured.as_ref().map(|st| with_riccati!(st, q => q.both_versions()))
    }

    /// Whether the Riccati solver tries its longer final step ([`riccati::Settings::trial_step`];
    /// on by default): the tests compare both.
    pub fn set_trial_step(&mut self, on: bool) {
        if let Some(st) = &mut self.structured {
            with_riccati!(st, q => q.settings.trial_step = on);
        }
    }

    /// The Riccati solver's [`riccati::Settings::restart_mu`] (10 by default): the tests compare
    /// it with infinity (never).
    pub fn set_restart_mu(&mut self, ratio: f64) {
        if let Some(st) = &mut self.structured {
            with_riccati!(st, q => q.settings.restart_mu = ratio);
        }
    }

    /// Clarabel's constraint matrix with the current Jacobians (with the Riccati backend a copy
    /// filled from its stages).
    fn clarabel_a(&self) -> std::borrow::Cow<'_, CscMatrix<f64>> {
        let Some(st) = &self.structured else { return std::borrow::Cow::Borrowed(&self.a) };
        let mut a = self.a.clone();
        with_riccati!(st, q => {
            for j in 0..self.layout.horizon {
                Self::write_jacobians_into(&mut a, (&self.pos_a, &self.pos_b), self.nx, j, q.a[j].as_slice(), q.b[j].as_slice());
            }
        });
        std::borrow::Cow::Owned(a)
    }

    /// The current data solved by Clarabel at tolerance `tol`, whatever the backend: its
    /// status and solution (the cross-check of the tests).
    pub fn clarabel_reference(&self, tol: f64) -> (QpStatus, Vec<f64>) {
        let a = self.clarabel_a();
        let mut s = match DefaultSolver::new(&self.p, &self.q, &a, &self.b, &self.cones, settings(self.layout.max_qp_iter.max(200), tol, f64::INFINITY)) {
            Ok(s) => s,
            Err(_) => return (QpStatus::InvalidData, vec![]),
        };
        s.solve();
        let status = clarabel_status(s.solution.status);
        (status, s.solution.x.clone())
    }

    /// The KKT point of `z`'s active set: the solution of the equality-constrained QP whose
    /// equalities are the dynamics and the inequality rows active at `z` (slack at most
    /// `active` times the larger of 1, the row's bound and its largest entry), from a dense LU
    /// of its KKT matrix. It is the QP's solution exactly (up to the LU's rounding) when it is
    /// feasible and the multipliers of its inequality rows are non-negative: [`ActiveSetPoint`]
    /// says how far from that it is. `None` when the KKT matrix is singular. A dense
    /// factorisation of a few hundred rows: for the cross-check ([`super::check`]), not the
    /// control loop.
    pub fn active_set_point(&self, z: &[f64], active: f64) -> Option<ActiveSetPoint> {
        let nz = z.len();
        let a = self.clarabel_a();
        let mut ad = DMatrix::<f64>::zeros(self.b.len(), nz);
        for c in 0..a.n {
            for k in a.colptr[c]..a.colptr[c + 1] {
                ad[(a.rowval[k], c)] = a.nzval[k];
            }
        }
        let n_eq = self.nx * (self.layout.horizon + 1);
        let az = &ad * nalgebra::DVector::from_column_slice(z);
        let rows: Vec<usize> =
            (0..self.b.len()).filter(|&i| i < n_eq || (self.b[i] - az[i]) <= active * (1.0 + self.b[i].abs().max(ad.row(i).amax()))).collect();
        let m = rows.len();
        let mut kkt = DMatrix::<f64>::zeros(nz + m, nz + m);
        let mut rhs = nalgebra::DVector::<f64>::zeros(nz + m);
        let p = &self.p;
        for c in 0..p.n {
            for k in p.colptr[c]..p.colptr[c + 1] {
                let r = p.rowval[k];
                kkt[(r, c)] += p.nzval[k];
                if r != c {
                    kkt[(c, r)] += p.nzval[k];
                }
            }
        }
        for (i, q) in self.q.iter().enumerate() {
            rhs[i] = -q;
        }
        for (k, &i) in rows.iter().enumerate() {
            for c in 0..nz {
                kkt[(nz + k, c)] = ad[(i, c)];
                kkt[(c, nz + k)] = ad[(i, c)];
            }
            rhs[nz + k] = self.b[i];
        }
        let sol = kkt.lu().solve(&rhs)?;
        let point = sol.as_slice()[..nz].to_vec();
        // P z + q + A' y = 0 with y >= 0 on the inequality rows (A z + s = b, s >= 0)
        let y = &sol.as_slice()[nz..];
        let scale = y.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        let negative_multiplier = rows.iter().zip(y).filter(|(i, _)| **i >= n_eq).map(|(_, v)| (-v).max(0.0)).fold(0.0, f64::max) / scale;
        let (_, violation) = self.evaluate_point(&point);
        point.iter().all(|v| v.is_finite()).then_some(ActiveSetPoint { z: point, violation, negative_multiplier })
    }

    /// The objective `1/2 z'Pz + q'z` and the largest constraint violation of a point `z`
    /// (the tests' judge between two solutions).
    pub fn evaluate_point(&self, z: &[f64]) -> (f64, f64) {
        let p = &self.p;
        let mut pz = vec![0.0; z.len()];
        for c in 0..p.n {
            for k in p.colptr[c]..p.colptr[c + 1] {
                let r = p.rowval[k];
                pz[r] += p.nzval[k] * z[c];
                if r != c {
                    pz[c] += p.nzval[k] * z[r];
                }
            }
        }
        let f = 0.5 * z.iter().zip(&pz).map(|(a, b)| a * b).sum::<f64>() + z.iter().zip(&self.q).map(|(a, b)| a * b).sum::<f64>();
        let a = self.clarabel_a();
        let mut az = vec![0.0; self.b.len()];
        for c in 0..a.n {
            for k in a.colptr[c]..a.colptr[c + 1] {
                az[a.rowval[k]] += a.nzval[k] * z[c];
            }
        }
        let n_eq = self.nx * (self.layout.horizon + 1);
        let mut worst: f64 = 0.0;
        for (i, (a, b)) in az.iter().zip(&self.b).enumerate() {
            // A z + s = b: equality rows s = 0, the rest s >= 0
            let s = b - a;
            worst = worst.max(if i < n_eq { s.abs() } else { (-s).max(0.0) });
        }
        (f, worst)
    }

    /// The planned state of stage `j` (nx values).
    pub fn x(&self, j: usize) -> &[f64] {
        &self.z[self.x_col + j * self.nx..self.x_col + (j + 1) * self.nx]
    }

    pub fn u(&self, j: usize) -> U {
        U::from_column_slice(&self.z[self.u_col + j * NU..self.u_col + (j + 1) * NU])
    }

    /// The largest slack of the last solution.
    pub fn max_slack(&self) -> f64 {
        self.z[self.e_col..].iter().copied().fold(0.0, f64::max)
    }
}

impl std::fmt::Debug for Ocp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Ocp {{ horizon: {}, variables: {}, rows: {}, A non-zeros: {} }}", self.layout.horizon, self.z.len(), self.b.len(), self.a.nzval.len())
    }
}

impl Clone for Ocp {
    fn clone(&self) -> Ocp {
        Ocp {
            layout: self.layout.clone(),
            nx: self.nx,
            ny: self.ny,
            x_col: self.x_col,
            u_col: self.u_col,
            e_col: self.e_col,
            slots: self.slots.clone(),
            slot_nz: self.slot_nz.clone(),
            row_dyn: self.row_dyn,
            a: self.a.clone(),
            pos_a: self.pos_a.clone(),
            pos_b: self.pos_b.clone(),
            off_pattern: self.off_pattern.clone(),
            b: self.b.clone(),
            q: self.q.clone(),
            grad: self.grad.clone(),
            grad_terminal: self.grad_terminal.clone(),
            p_state: self.p_state.clone(),
            scratch_wm: self.scratch_wm.clone(),
            scratch_p: self.scratch_p.clone(),
            p_changed: self.p_changed,
            p_mask: self.p_mask.clone(),
            // a Clarabel solver cannot be cloned: the copy builds its own on its first solve
            solver: None,
            p: self.p.clone(),
            cones: self.cones.clone(),
            pattern_violation: self.pattern_violation,
            structured: self.structured.clone(),
            slot_in_stage: self.slot_in_stage.clone(),
            clarabel_tol: self.clarabel_tol,
            z: self.z.clone(),
            iterations: self.iterations,
            objective: self.objective,
        }
    }
}
