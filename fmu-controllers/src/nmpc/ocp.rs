//! The optimal control problem of SPEC §7.2/§7.3 as one sparse QP per SQP iteration, solved by
//! Clarabel (direct multiple shooting; the cost is quadratic in x and u, so the Gauss–Newton
//! Hessian is the exact one and `P` never changes).
//!
//! Variables `z = [x_0 .. x_N | u_0 .. u_(N-1) | slacks]`. Constraints, Clarabel's `A z + s = b`:
//!
//! ```text
//! x_0 = x_meas                                                  (zero cone)
//! x_(j+1) - A_j x_j - B_j u_j = F(xb_j, ub_j) - A_j xb_j - B_j ub_j  (zero cone, linearised at xb, ub)
//! lo_k <= g_k . u_j <= hi_k                                     (hard input rows: box or general)
//! lo_jk - e_lo <= c_k . x_j <= hi_jk + e_hi,   e >= 0           (soft state rows, j = 1..N)
//! ```
//!
//! Cost `sum_(j<N) |M x_j - y_j|²_W + |u_j - u_ref,j|²_R + |M x_N - y_N|²_WN + sum (l1 e + l2 e²)`
//! (the slack penalties `l1, l2` per soft row)
//! (NMPC: `M = I`, `y = r`; PSMC: `M` maps the state to the sliding variables).
//!
//! The sparsity pattern is built once; every solve writes the new `A_j, B_j` values, `b` and `q`
//! in place (`update_A`, `update_b`, `update_q`), with presolve off so that Clarabel allows it. Nothing is allocated per solve except inside Clarabel's own solve.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, SVector};

use super::euler_model::{Ax, Bu, NU, NX, U, X};

/// A hard input row `lo <= g . u <= hi`.
#[derive(Clone, Copy, Debug)]
pub struct InputRow {
    pub g: U,
    pub lo: f64,
    pub hi: f64,
}

/// A soft state row `c . x_j` in `[lo_j, hi_j]` (bounds set per solve), on stages `first..=N`
/// (`terminal_only`: on `N` alone).
#[derive(Clone, Copy, Debug)]
pub struct SoftRow {
    pub c: X,
    pub terminal_only: bool,
    /// Slack penalties of this row: linear and quadratic.
    pub l1: f64,
    pub l2: f64,
}

#[derive(Clone, Debug)]
pub struct Layout {
    pub horizon: usize,
    /// Output map `M` (ny x NX) of the state cost.
    pub m: DMatrix<f64>,
    pub w: DMatrix<f64>,
    pub w_terminal: DMatrix<f64>,
    pub r: U,
    pub inputs: Vec<InputRow>,
    pub soft: Vec<SoftRow>,
    pub max_qp_iter: u32,
}

/// How one QP ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpStatus {
    Solved,
    /// Solved to reduced accuracy.
    Inaccurate,
    /// Anything else (infeasible, iteration limit, numerical trouble, non-finite result).
    Failed,
}

pub struct Ocp {
    pub layout: Layout,
    ny: usize,
    n_var: usize,
    x_col: usize,
    u_col: usize,
    e_col: usize,
    /// Soft rows active per stage: (stage, soft index, slack column of the upper side).
    soft_slots: Vec<(usize, usize, usize)>,
    row_dyn: usize,
    row_soft: usize,
    a: CscMatrix<f64>,
    /// nz index of -A_j[r, c] at [(j * NX + r) * NX + c] and of -B_j[r, c] at [(j * NX + r) * NU + c].
    pos_a: Vec<usize>,
    pos_b: Vec<usize>,
    b: Vec<f64>,
    q: Vec<f64>,
    solver: Option<DefaultSolver<f64>>,
    p: CscMatrix<f64>,
    cones: Vec<SupportedConeT<f64>>,
    /// The last solution.
    pub z: Vec<f64>,
    pub iterations: u32,
    pub objective: f64,
}

/// Clarabel's settings: presolve off (so that the data can be updated in place; the
/// equilibration computed at the first solve is kept for the later ones), iterative refinement
/// off (about halves the solve time here), tolerances 1e-6. Without equilibration the PSMC
/// problem (weights up to 71² on the sliding variables) stalls with "insufficient progress".
fn settings(max_iter: u32) -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        equilibrate_enable: true,
        iterative_refinement_enable: false,
        tol_gap_abs: 1e-6,
        tol_gap_rel: 1e-6,
        tol_feas: 1e-6,
        max_iter,
        ..DefaultSettings::default()
    }
}

impl Ocp {
    pub fn new(layout: Layout) -> Result<Ocp, String> {
        let n = layout.horizon;
        if n == 0 {
            return Err("horizon must be at least 1".into());
        }
        let ny = layout.m.nrows();
        if layout.m.ncols() != NX || layout.w.shape() != (ny, ny) || layout.w_terminal.shape() != (ny, ny) {
            return Err("cost matrices have inconsistent sizes".into());
        }
        let x_col = 0;
        let u_col = (n + 1) * NX;
        let e_col = u_col + n * NU;
        let mut soft_slots = Vec::new();
        let mut ne = 0;
        for j in 1..=n {
            for (k, s) in layout.soft.iter().enumerate() {
                if !s.terminal_only || j == n {
                    soft_slots.push((j, k, e_col + ne));
                    ne += 2;
                }
            }
        }
        let n_var = e_col + ne;
        let row_dyn = NX;
        let row_in = NX * (n + 1);
        let row_soft = row_in + 2 * layout.inputs.len() * n;
        let row_e = row_soft + 2 * soft_slots.len();
        let n_row = row_e + ne;
        // triplets; tags: 0 = constant, 1 = A entry, 2 = B entry (with its slot)
        let mut trip: Vec<(usize, usize, f64, u8, usize)> = Vec::new();
        for c in 0..NX {
            trip.push((c, x_col + c, 1.0, 0, 0));
        }
        for j in 0..n {
            for r in 0..NX {
                let row = row_dyn + j * NX + r;
                trip.push((row, x_col + (j + 1) * NX + r, 1.0, 0, 0));
                for c in 0..NX {
                    trip.push((row, x_col + j * NX + c, 0.0, 1, (j * NX + r) * NX + c));
                }
                for c in 0..NU {
                    trip.push((row, u_col + j * NU + c, 0.0, 2, (j * NX + r) * NU + c));
                }
            }
        }
        for j in 0..n {
            for (k, g) in layout.inputs.iter().enumerate() {
                let row = row_in + 2 * (j * layout.inputs.len() + k);
                for c in 0..NU {
                    if g.g[c] != 0.0 {
                        trip.push((row, u_col + j * NU + c, g.g[c], 0, 0));
                        trip.push((row + 1, u_col + j * NU + c, -g.g[c], 0, 0));
                    }
                }
            }
        }
        for (i, &(j, k, ecol)) in soft_slots.iter().enumerate() {
            let row = row_soft + 2 * i;
            let c = &layout.soft[k].c;
            for s in 0..NX {
                if c[s] != 0.0 {
                    trip.push((row, x_col + j * NX + s, c[s], 0, 0));
                    trip.push((row + 1, x_col + j * NX + s, -c[s], 0, 0));
                }
            }
            trip.push((row, ecol, -1.0, 0, 0));
            trip.push((row + 1, ecol + 1, -1.0, 0, 0));
        }
        for e in 0..ne {
            trip.push((row_e + e, e_col + e, -1.0, 0, 0));
        }
        trip.sort_by_key(|t| (t.1, t.0));
        let mut colptr = vec![0usize; n_var + 1];
        let mut rowval = Vec::with_capacity(trip.len());
        let mut nzval = Vec::with_capacity(trip.len());
        let mut pos_a = vec![0usize; n * NX * NX];
        let mut pos_b = vec![0usize; n * NX * NU];
        for (i, &(r, c, v, tag, slot)) in trip.iter().enumerate() {
            colptr[c + 1] += 1;
            rowval.push(r);
            nzval.push(v);
            match tag {
                1 => pos_a[slot] = i,
                2 => pos_b[slot] = i,
                _ => {}
            }
        }
        for c in 0..n_var {
            colptr[c + 1] += colptr[c];
        }
        let a = CscMatrix::new(n_row, n_var, colptr, rowval, nzval);
        // P: upper triangle of blockdiag(2 M'WM, ..., 2 M'WN M, 2R, ..., 2 l2 I)
        let mtwm = 2.0 * layout.m.transpose() * &layout.w * &layout.m;
        let mtwnm = 2.0 * layout.m.transpose() * &layout.w_terminal * &layout.m;
        let mut pc = vec![0usize; n_var + 1];
        let mut pr = Vec::new();
        let mut pv = Vec::new();
        for col in 0..n_var {
            if col < u_col {
                let j = col / NX;
                let c = col % NX;
                let blk = if j == n { &mtwnm } else { &mtwm };
                for r in 0..=c {
                    if blk[(r, c)] != 0.0 || r == c {
                        pr.push(j * NX + r);
                        pv.push(blk[(r, c)]);
                    }
                }
            } else if col < e_col {
                pr.push(col);
                pv.push(2.0 * layout.r[(col - u_col) % NU]);
            } else {
                let slot = (col - e_col) / 2;
                pr.push(col);
                pv.push(2.0 * layout.soft[soft_slots[slot].1].l2);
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
        for e in 0..ne {
            q[e_col + e] = layout.soft[soft_slots[e / 2].1].l1;
        }
        let cones = vec![SupportedConeT::ZeroConeT(NX * (n + 1)), SupportedConeT::NonnegativeConeT(n_row - NX * (n + 1))];
        Ok(Ocp {
            layout,
            ny,
            n_var,
            x_col,
            u_col,
            e_col,
            soft_slots,
            row_dyn,
            row_soft,
            a,
            pos_a,
            pos_b,
            b,
            q,
            solver: None,
            p,
            cones,
            z: vec![0.0; n_var],
            iterations: 0,
            objective: 0.0,
        })
    }

    pub fn n_var(&self) -> usize {
        self.n_var
    }

    /// Write the linearisation of stage `j`: `x_(j+1) = f + A (x - xb) + B (u - ub)`.
    pub fn set_dynamics(&mut self, j: usize, f: &X, a: &Ax, bm: &Bu, xb: &X, ub: &U) {
        for r in 0..NX {
            for c in 0..NX {
                self.a.nzval[self.pos_a[(j * NX + r) * NX + c]] = -a[(r, c)];
            }
            for c in 0..NU {
                self.a.nzval[self.pos_b[(j * NX + r) * NU + c]] = -bm[(r, c)];
            }
        }
        let c = f - a * xb - bm * ub;
        for r in 0..NX {
            self.b[self.row_dyn + j * NX + r] = c[r];
        }
    }

    pub fn set_initial_state(&mut self, x0: &X) {
        self.b[..NX].copy_from_slice(x0.as_slice());
    }

    /// Stage cost targets: `y_j` for `j = 0..=N` (ny each) and `u_ref,j` for `j < N`.
    pub fn set_targets(&mut self, y: &[SVector<f64, 12>], u_ref: &[U]) {
        let n = self.layout.horizon;
        for j in 0..=n {
            let w = if j == n { &self.layout.w_terminal } else { &self.layout.w };
            let yj = y[j].rows(0, self.ny).clone_owned();
            let g = -2.0 * self.layout.m.transpose() * (w * yj);
            for c in 0..NX {
                self.q[self.x_col + j * NX + c] = g[c];
            }
        }
        for j in 0..n {
            for c in 0..NU {
                self.q[self.u_col + j * NU + c] = -2.0 * self.layout.r[c] * u_ref[j][c];
            }
        }
    }

    /// Bounds of the soft rows: `bounds(stage, soft index) -> (lo, hi)`.
    pub fn set_soft_bounds(&mut self, bounds: impl Fn(usize, usize) -> (f64, f64)) {
        for (i, &(j, k, _)) in self.soft_slots.iter().enumerate() {
            let (lo, hi) = bounds(j, k);
            self.b[self.row_soft + 2 * i] = hi;
            self.b[self.row_soft + 2 * i + 1] = -lo;
        }
    }

    /// Solve the QP with the current data.
    pub fn solve(&mut self) -> QpStatus {
        let ok = match &mut self.solver {
            Some(s) => s.update_A(&self.a.nzval).is_ok() && s.update_b(&self.b).is_ok() && s.update_q(&self.q).is_ok(),
            None => false,
        };
        if !ok {
            match DefaultSolver::new(&self.p, &self.q, &self.a, &self.b, &self.cones, settings(self.layout.max_qp_iter)) {
                Ok(s) => self.solver = Some(s),
                Err(_) => return QpStatus::Failed,
            }
        }
        let Some(s) = self.solver.as_mut() else { return QpStatus::Failed };
        s.solve();
        let sol = &s.solution;
        self.iterations = sol.iterations;
        self.objective = sol.obj_val;
        let status = match sol.status {
            SolverStatus::Solved => QpStatus::Solved,
            SolverStatus::AlmostSolved => QpStatus::Inaccurate,
            _ => QpStatus::Failed,
        };
        if status != QpStatus::Failed {
            if sol.x.iter().any(|v| !v.is_finite()) {
                return QpStatus::Failed;
            }
            self.z.copy_from_slice(&sol.x);
        }
        status
    }

    pub fn x(&self, j: usize) -> X {
        X::from_column_slice(&self.z[self.x_col + j * NX..self.x_col + (j + 1) * NX])
    }

    pub fn u(&self, j: usize) -> U {
        U::from_column_slice(&self.z[self.u_col + j * NU..self.u_col + (j + 1) * NU])
    }

    /// The largest slack of the last solution.
    pub fn max_slack(&self) -> f64 {
        self.z[self.e_col..].iter().copied().fold(0.0, f64::max)
    }

    /// Drop the solver (the next solve builds it anew): for clones and tests.
    pub fn reset_solver(&mut self) {
        self.solver = None;
    }
}

impl std::fmt::Debug for Ocp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Ocp {{ horizon: {}, variables: {}, rows: {} }}", self.layout.horizon, self.n_var, self.b.len())
    }
}

impl Clone for Ocp {
    fn clone(&self) -> Ocp {
        Ocp {
            layout: self.layout.clone(),
            ny: self.ny,
            n_var: self.n_var,
            x_col: self.x_col,
            u_col: self.u_col,
            e_col: self.e_col,
            soft_slots: self.soft_slots.clone(),
            row_dyn: self.row_dyn,
            row_soft: self.row_soft,
            a: self.a.clone(),
            pos_a: self.pos_a.clone(),
            pos_b: self.pos_b.clone(),
            b: self.b.clone(),
            q: self.q.clone(),
            // a Clarabel solver cannot be cloned: the copy builds its own on its first solve
            solver: None,
            p: self.p.clone(),
            cones: self.cones.clone(),
            z: self.z.clone(),
            iterations: self.iterations,
            objective: self.objective,
        }
    }
}
