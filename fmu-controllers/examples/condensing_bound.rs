//! A lower bound on a condensed QP solver's time, against our Riccati interior-point solver's
//! as flown, in one process on the same closed-loop QPs (a condensed variant would be built if
//! it measured faster). Run: `cargo run --release -p fmu-controllers --example condensing_bound`.
//!
//! The NMPC (the FMU's defaults: N = 20, RK4, the rotor set, real-time iteration) flies the
//! helix from 0.5 m off on the plant library for 10 s. An interior-point method visits the same
//! iterates whichever way it solves its Newton systems, so a condensed variant would need the
//! iterations ours needed, each with at least a Cholesky factorisation of the condensed
//! Hessian `H + G' Sigma G` (80 x 80: the rotor rows' `Sigma` change every iteration), after
//! condensing the QP once (the sensitivities `Gamma_ij = A_(i-1) ... A_(j+1) B_j` and
//! `H = Gamma' Q Gamma + R`, by the backward recursion `S_ij = Q_i Gamma_ij + A_i' S_(i+1)j`,
//! `H_kj = B_k' S_(k+1)j`, with fixed-size 12 x 12 and 12 x 4 blocks). Left out, in the
//! condensed variant's favour: the soft rows' `G' Sigma G` (40 dense rows), the rotor rows'
//! update, the triangular solves, the residuals and the step lengths. Our figure is the whole
//! QP solve (`qp_time`: all of it).
//!
//! The condensed Hessian is checked on every QP (`u' H u` against the cost of the states `u`
//! drives, to 1e-10).
//!
//! Measured on the project's 2-core machine, three runs, medians over the 1000 QPs
//! (1.76 iterations each): ours 34.1-35.6 us for the whole solve; condensing 70.7-74.6 us, one
//! Cholesky 21.6-22.2 us, the bound 93.4-97.8 us, 2.7 times ours. The factorisations alone
//! (1.76 x 22 us) already take longer than our whole solve, whatever the condensing costs
//! (exploiting `A_j`'s sparsity could cut it): the variant is not built.

use std::time::Instant;

use fmi2_export::Values;
use fmu_controllers::controller::{Controller, State};
use fmu_controllers::nmpc::euler_model::{Ax, Bu, NX};
use fmu_controllers::nmpc::ocp::NU;
use fmu_controllers::nmpc::Nmpc;
use fmu_controllers::nmpc_fmus::{nmpc_vars, NmpcDecl};
use fmu_controllers::shell::Declaration;
use fmu_controllers::trajectory::{Shape, Trajectory};
use fmu_plant::dynamics::Loads;
use fmu_plant::params::Body;
use fmu_plant::plant::{Initial, Integrator, Plant};
use nalgebra::{DMatrix, SMatrix, Vector3, Vector4};

type Gamma = SMatrix<f64, NX, NU>;

/// One QP's dynamics and cost: `A_j`, `B_j`, the diagonal `Q`, `R` and the terminal factor.
struct Qp<'a> {
    a: &'a [Ax],
    b: &'a [Bu],
    q: &'a [f64; NX],
    r: &'a [f64; NU],
    terminal: f64,
}

/// Allocated once: the condensed Hessian and the sensitivities' columns.
struct Workspace {
    h: DMatrix<f64>,
    gamma: Vec<Gamma>,
    s: Vec<Gamma>,
}

/// Condense one QP's dynamics and cost: the 80 x 80 Hessian (the gradient's cost is of the
/// same order and left out).
fn condense(qp: &Qp, w: &mut Workspace) {
    let Qp { a, b, q, r, terminal } = *qp;
    let Workspace { h, gamma, s } = w;
    let n = b.len();
    h.fill(0.0);
    for j in 0..n {
        // Gamma_(i, j) for i = j + 1 ..= n (the state after stage i - 1's input)
        gamma[j + 1] = b[j];
        for i in j + 1..n {
            gamma[i + 1] = a[i] * gamma[i];
        }
        // S_(i, j) backwards from the terminal stage
        s[n] = gamma[n] * terminal;
        for k in 0..NX {
            for c in 0..NU {
                s[n][(k, c)] *= q[k];
            }
        }
        for i in (j + 1..n).rev() {
            let mut qg = gamma[i];
            for k in 0..NX {
                for c in 0..NU {
                    qg[(k, c)] *= q[k];
                }
            }
            s[i] = qg + a[i].transpose() * s[i + 1];
        }
        // H_(k, j) = B_k' S_(k + 1, j) for k >= j
        for k in j..n {
            let blk = b[k].transpose() * s[k + 1];
            for (rr, cc) in (0..NU).flat_map(|rr| (0..NU).map(move |cc| (rr, cc))) {
                h[(k * NU + rr, j * NU + cc)] = blk[(rr, cc)];
                h[(j * NU + cc, k * NU + rr)] = blk[(rr, cc)];
            }
        }
        for c in 0..NU {
            h[(j * NU + c, j * NU + c)] += r[c];
        }
    }
}

/// `u' H u` against the cost of the states `u` drives from `x_0 = 0` (the condensing is
/// right): relative difference.
fn check(qp: &Qp, h: &DMatrix<f64>) -> f64 {
    let Qp { a, b, q, r, terminal } = *qp;
    let n = b.len();
    let u: Vec<SMatrix<f64, NU, 1>> = (0..n).map(|j| SMatrix::<f64, NU, 1>::from_fn(|i, _| ((3 * j + i) as f64 * 0.7).sin())).collect();
    let mut x = SMatrix::<f64, NX, 1>::zeros();
    let mut cost = 0.0;
    for j in 0..n {
        cost += (0..NU).map(|i| r[i] * u[j][i] * u[j][i]).sum::<f64>();
        x = a[j] * x + b[j] * u[j];
        let w = if j + 1 == n { terminal } else { 1.0 };
        cost += w * (0..NX).map(|i| q[i] * x[i] * x[i]).sum::<f64>();
    }
    let uv = nalgebra::DVector::from_iterator(n * NU, u.iter().flat_map(|v| v.iter().copied()));
    let quad = uv.dot(&(h * &uv));
    (quad - cost).abs() / cost.abs()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let v = Values::from_start(nmpc_vars::VARIABLES);
    let shell = fmu_controllers::shell::settings(&v).expect("the FMU's defaults");
    let mut c: Nmpc = NmpcDecl::build(&v, shell).expect("the FMU's defaults");
    let s = c.settings.clone();
    let n = s.horizon;
    let tr = Trajectory::new(Shape::Helix);
    let init = Initial { position: Vector3::new(0.5, 0.0, 0.0), velocity: Vector3::zeros(), angles: Vector3::zeros(), rates: Vector3::zeros() };
    let body = Body::default();
    let mut plant = Plant::new(body, &init, false, Integrator::Rk4, 1e-3, false);
    let mut loads = Loads { mass: body.mass, inertia: body.inertia, ..Loads::default() };

    let mut w = Workspace { h: DMatrix::zeros(n * NU, n * NU), gamma: vec![Gamma::zeros(); n + 1], s: vec![Gamma::zeros(); n + 1] };
    let (mut ours, mut condensing, mut factor, mut bound) = (vec![], vec![], vec![], vec![]);
    let mut iterations = vec![];
    let dt = s.h;
    for k in 0..1000 {
        let t = k as f64 * dt;
        let r = plant.report(&loads);
        let x = State {
            pos: r.position,
            vel: r.velocity,
            euler: r.angles,
            euler_rates: r.angle_rates,
            quat: Vector4::new(r.attitude.w, r.attitude.i, r.attitude.j, r.attitude.k),
            body_rates: r.rates,
        };
        let cmd = c.command(t, &x, &tr);
        let stats = c.stats.solve;
        // the QP's Jacobians along the plan (their cost is the linearisation's, common to both)
        let (a, b): (Vec<Ax>, Vec<Bu>) = (0..n).map(|j| s.model.rk4(&c.engine.plan.xs[j], &c.engine.plan.us[j], dt)).map(|(_, a, b)| (a, b)).unzip();
        let qp = Qp { a: &a, b: &b, q: &s.q, r: &s.r, terminal: s.terminal };
        let started = Instant::now();
        condense(&qp, &mut w);
        let t_condense = started.elapsed().as_secs_f64();
        let e = check(&qp, &w.h);
        assert!(e < 1e-10, "step {k}: the condensed Hessian is off by {e:.1e}");
        // one iteration's factorisation (timed alone), with a diagonal Sigma on the input rows
        let mut m = w.h.clone();
        for i in 0..n * NU {
            m[(i, i)] += 1e-3 * (1.0 + i as f64);
        }
        let started = Instant::now();
        let chol = m.cholesky().expect("the condensed Hessian is positive definite");
        let t_factor = started.elapsed().as_secs_f64();
        std::hint::black_box(&chol);
        let its = stats.qp_iterations.max(1) as f64;
        ours.push(stats.qp_seconds);
        condensing.push(t_condense);
        factor.push(t_factor);
        bound.push(t_condense + its * t_factor);
        iterations.push(its);
        loads.thrust = cmd.wrench[0];
        loads.torque = Vector3::new(cmd.wrench[1], cmd.wrench[2], cmd.wrench[3]);
        c.advance(t, dt, &x, &tr);
        assert!(plant.step(&loads, dt), "the state became non-finite at t = {t}");
    }
    let mean_its = iterations.iter().sum::<f64>() / iterations.len() as f64;
    let ratio: Vec<f64> = bound.iter().zip(&ours).map(|(b, o)| b / o).collect();
    let (mo, mc, mf, mb, mr) = (median(&mut ours), median(&mut condensing), median(&mut factor), median(&mut bound), median(&mut ratio.clone()));
    println!("{} closed-loop QPs (NMPC RTI, N = {n}, helix from 0.5 m off), {mean_its:.2} iterations per QP (ours, as flown)", ours.len());
    println!("ours, the whole QP solve:                  median {:7.1} us", 1e6 * mo);
    println!("condensed: condensing once                 median {:7.1} us", 1e6 * mc);
    println!("condensed: one Cholesky of the 80 x 80     median {:7.1} us", 1e6 * mf);
    println!("condensed lower bound (condense + its x factor): median {:7.1} us, {mr:.1} x ours (median of the per-QP ratios)", 1e6 * mb);
}
