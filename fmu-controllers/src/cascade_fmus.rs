//! The FMU declarations of the cascade controllers `ibc`, `smc`, `dsmc`, `pid` (MODEL.md §7.1): each
//! is its gains (thesis defaults; PID's are ours, the thesis gives none) and its diagnostics on
//! top of the common shell.

use fmi2_export::{ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

use crate::attitude::TiltLimit;
use crate::cascade::{Cascade, CascadeSettings, Dsmc, Ibc, Law, Pid, Smc};
use crate::controller::State;
use crate::shell::{ControllerFmu, Declaration, ShellSettings};
use crate::trajectory::Trajectory;

fn gains(v: &Values, first: u32, vars: &[Variable]) -> Result<[f64; 6], ModelError> {
    let g = v.reals::<6>(first);
    for (k, x) in g.iter().enumerate() {
        if *x < 0.0 {
            return Err(ModelError::new(format!("gain '{}' = {x} must not be negative", vars[first as usize + k].name)));
        }
    }
    Ok(g)
}

/// Write a channel diagnostic per channel for the current state.
fn per_channel<L: Law>(
    c: &mut Cascade<L>,
    t: f64,
    x: &State,
    tr: &Trajectory,
    v: &mut Values,
    first: u32,
    f: impl Fn(&L, usize, &crate::cascade::Channel) -> f64,
) {
    let ev = c.evaluation(t, x, tr);
    for (i, ch) in ev.channels.iter().enumerate() {
        v.set_real(first + i as u32, f(&c.law, i, ch));
    }
}

pub mod ibc_vars {
    crate::cascade_variables! {
        BETA[channels] = parameter("beta", [3.61, 3.61, 10.0, 180.0, 180.0, 24.0], "1/s2", "1/s2", "IBC integral gain beta (Table 3.1)").min(0.0),
        ALPHA1[channels] = parameter("alpha1", [3.35, 3.35, 6.0, 27.0, 27.0, 10.0], "1/s", "1/s", "IBC gain alpha1").min(0.0),
        ALPHA2[channels] = parameter("alpha2", [4.15, 4.15, 6.0, 10.0, 10.0, 5.0], "1/s", "1/s", "IBC gain alpha2").min(0.0),
        P[channels] = output("p", "m.s", "rad.s", "Integral of the error").feedthrough(),
    }
}

/// The cascades' settings: the shell's, with the parameters only the cascades have (the same
/// value references in every cascade, [`crate::shell::cascade_common`]).
pub fn cascade_settings(v: &Values, s: ShellSettings) -> CascadeSettings {
    use crate::shell::cascade_common::*;
    let t_max = v.real(THRUST_MAX);
    CascadeSettings {
        model: s.model,
        limit: TiltLimit { a_max: t_max / s.model.mass, ..s.limit },
        h: s.h,
        rate_filter: v.real(RATE_FILTER),
        desired_rates: v.bool(DESIRED_RATES),
        command_limits: [t_max, v.real(TAU_MAX_XY), v.real(TAU_MAX_Z)],
        inputs: s.inputs,
        desired_heading_tilt: v.bool(DESIRED_HEADING_TILT),
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct IbcDecl;

impl Declaration for IbcDecl {
    type C = Cascade<Ibc>;
    const IDENTIFIER: &'static str = "ibc";
    const DESCRIPTION: &'static str = "Integral backstepping cascade controller (MODEL.md §7.1, thesis 3.3)";
    const VARIABLES: &'static [Variable] = ibc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Self::C, ModelError> {
        let s = cascade_settings(v, s);
        use ibc_vars::*;
        let law =
            Ibc { beta: gains(v, BETA_X, VARIABLES)?, alpha1: gains(v, ALPHA1_X, VARIABLES)?, alpha2: gains(v, ALPHA2_X, VARIABLES)?, integral: [0.0; 6] };
        Ok(Cascade::new(s, law))
    }

    fn diagnostics(c: &mut Self::C, _t: f64, _x: &State, _tr: &Trajectory, v: &mut Values) {
        v.set_reals(ibc_vars::P_X, &c.law.integral);
    }
}

pub type IbcFmu = ControllerFmu<IbcDecl>;

pub mod smc_vars {
    crate::cascade_variables! {
        LAMBDA[channels] = parameter("lambda", [3.0, 3.0, 4.0, 15.0, 15.0, 3.0], "1/s", "1/s", "SMC surface slope lambda (3.4.3)").min(0.0),
        KAPPA[channels] = parameter("kappa", [0.15, 0.15, 0.2, 0.5, 0.5, 0.1], "m/s2", "rad/s2", "SMC switching gain kappa").min(0.0),
        MU[channels] = parameter("mu", [1.5, 1.5, 2.0, 20.0, 20.0, 6.0], "1/s", "1/s", "SMC proportional reaching gain mu").min(0.0),
        ETA_POS = V::parameter("eta_pos", 0.05, "m/s", "Boundary layer eta of psign(S) = S/(|S| + eta), position channels").min(0.0),
        ETA_ATT = V::parameter("eta_att", 0.05, "rad/s", "Boundary layer eta, attitude channels").min(0.0),
        S[channels] = output("s", "m/s", "rad/s", "Sliding variable S = e' + lambda e").feedthrough(),
    }
}

/// `[eta_pos; 3, eta_att; 3]` as the laws use one eta per channel.
fn etas(v: &Values, pos: u32, att: u32) -> Result<(f64, f64), ModelError> {
    let (p, a) = (v.real(pos), v.real(att));
    if p <= 0.0 || a <= 0.0 {
        return Err(ModelError::new(format!("boundary layers eta_pos = {p}, eta_att = {a} must be positive")));
    }
    Ok((p, a))
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SmcDecl;

impl Declaration for SmcDecl {
    type C = Cascade<Smc>;
    const IDENTIFIER: &'static str = "smc";
    const DESCRIPTION: &'static str = "Sliding-mode cascade controller with psign boundary layer (MODEL.md §7.1, thesis 3.4)";
    const VARIABLES: &'static [Variable] = smc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Self::C, ModelError> {
        let s = cascade_settings(v, s);
        use smc_vars::*;
        let eta = etas(v, ETA_POS, ETA_ATT)?;
        let law = Smc {
            lambda: gains(v, LAMBDA_X, VARIABLES)?,
            kappa: gains(v, KAPPA_X, VARIABLES)?,
            mu: gains(v, MU_X, VARIABLES)?,
            eta: [eta.0, eta.0, eta.0, eta.1, eta.1, eta.1],
        };
        Ok(Cascade::new(s, law))
    }

    fn diagnostics(c: &mut Self::C, t: f64, x: &State, tr: &Trajectory, v: &mut Values) {
        per_channel(c, t, x, tr, v, smc_vars::S_X, |l, i, ch| l.surface(i, ch));
    }
}

pub type SmcFmu = ControllerFmu<SmcDecl>;

pub mod dsmc_vars {
    crate::cascade_variables! {
        LAMBDA[channels] = parameter("lambda", [2.5, 2.5, 3.0, 15.0, 15.0, 3.0], "1/s", "1/s", "DSMC surface slope lambda (Table 4.1)").min(0.0),
        MU[channels] = parameter("mu", [0.1, 0.1, 0.1, 0.5, 0.5, 0.15], "m/s2", "rad/s2", "DSMC reaching gain mu").min(0.0),
        SIGMA[channels] = parameter("sigma", [3.0, 3.0, 4.0, 20.0, 20.0, 5.0], "1/s", "1/s", "DSMC proportional reaching rate sigma").min(0.0),
        ETA_POS = V::parameter("eta_pos", 0.05, "m/s", "Boundary layer eta of psign, position channels").min(0.0),
        ETA_ATT = V::parameter("eta_att", 0.05, "rad/s", "Boundary layer eta, attitude channels").min(0.0),
        S[channels] = output("s", "m/s", "rad/s", "Sliding variable s = e' + lambda e").feedthrough(),
        BAND[channels] = output("band", "m/s", "rad/s", "Quasi-sliding band h mu/(1 - h sigma)").feedthrough(),
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DsmcDecl;

impl Declaration for DsmcDecl {
    type C = Cascade<Dsmc>;
    const IDENTIFIER: &'static str = "dsmc";
    const DESCRIPTION: &'static str = "Discrete sliding-mode cascade controller with reaching law (MODEL.md §7.1, thesis 4.2)";
    const VARIABLES: &'static [Variable] = dsmc_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Self::C, ModelError> {
        let s = cascade_settings(v, s);
        use dsmc_vars::*;
        let eta = etas(v, ETA_POS, ETA_ATT)?;
        let sigma = gains(v, SIGMA_X, VARIABLES)?;
        if let Some(k) = sigma.iter().position(|&sg| s.h * sg >= 1.0) {
            return Err(ModelError::new(format!("'{}' = {}: h sigma must be below 1", VARIABLES[SIGMA_X as usize + k].name, sigma[k])));
        }
        let law = Dsmc { lambda: gains(v, LAMBDA_X, VARIABLES)?, mu: gains(v, MU_X, VARIABLES)?, sigma, eta: [eta.0, eta.0, eta.0, eta.1, eta.1, eta.1] };
        Ok(Cascade::new(s, law))
    }

    fn diagnostics(c: &mut Self::C, t: f64, x: &State, tr: &Trajectory, v: &mut Values) {
        per_channel(c, t, x, tr, v, dsmc_vars::S_X, |l, i, ch| l.surface(i, ch));
        for i in 0..6 {
            v.set_real(dsmc_vars::BAND_X + i as u32, c.law.band(i, c.settings.h));
        }
    }
}

pub type DsmcFmu = ControllerFmu<DsmcDecl>;

pub mod pid_vars {
    crate::cascade_variables! {
        KP[xyz] = parameter("kp", [11.0, 11.0, 17.75], "1/s2", "Position P gain").min(0.0),
        KI[xyz] = parameter("ki", [6.0, 6.0, 13.1], "1/s3", "Position I gain").min(0.0),
        KD[xyz] = parameter("kd", [6.0, 6.0, 7.5], "1/s", "Position D gain (on the velocity error)").min(0.0),
        KA[angles] = parameter("ka", [12.0, 12.0, 4.0], "1/s", "Angle P gain to the rate set-point").min(0.0),
        KR[angles] = parameter("kr", [40.0, 40.0, 16.0], "1/s", "Rate P gain").min(0.0),
        KRI[angles] = parameter("kri", [2.0, 2.0, 1.0], "1/s2", "Rate I gain").min(0.0),
        KRD[angles] = parameter("krd", [0.0, 0.0, 0.0], "1", "Rate D gain").min(0.0),
        ILIM[channels] = parameter("i_limit", [2.0, 2.0, 3.0, 5.0, 5.0, 2.0], "m/s2", "rad/s2", "Anti-windup: largest integral term").min(0.0),
        I[channels] = output("i", "m.s", "rad", "Integral of the error (position; the rate error for the angles)").feedthrough(),
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PidDecl;

impl Declaration for PidDecl {
    type C = Cascade<Pid>;
    const IDENTIFIER: &'static str = "pid";
    const DESCRIPTION: &'static str =
        "PID cascade: position PID, desired angles, angle P, rate PID, with anti-windup (MODEL.md §7.1, thesis ch. 5 structure; our gains)";
    const VARIABLES: &'static [Variable] = pid_vars::VARIABLES;

    fn build(v: &Values, s: ShellSettings) -> Result<Self::C, ModelError> {
        let s = cascade_settings(v, s);
        use pid_vars::*;
        let r3 = |vr: u32| v.reals::<3>(vr);
        let law = Pid {
            kp: r3(KP_X),
            ki: r3(KI_X),
            kd: r3(KD_X),
            ka: r3(KA_PHI),
            kr: r3(KR_PHI),
            kri: r3(KRI_PHI),
            krd: r3(KRD_PHI),
            i_limit: gains(v, ILIM_X, VARIABLES)?,
            integral: [0.0; 6],
            previous_rate_error: [None; 3],
        };
        Ok(Cascade::new(s, law))
    }

    fn diagnostics(c: &mut Self::C, _t: f64, _x: &State, _tr: &Trajectory, v: &mut Values) {
        v.set_reals(pid_vars::I_X, &c.law.integral);
    }
}

pub type PidFmu = ControllerFmu<PidDecl>;

/// The laws with the FMUs' default gains (read from the variable tables), and with the thesis'
/// original gains (`thesis_gains.toml`, the one source of them).
#[cfg(test)]
pub mod defaults {
    use super::*;

    /// The law of `D` with its defaults and `set` applied by parameter name.
    pub fn law_with<D: Declaration<C = Cascade<L>>, L: Law>(set: &[(String, f64)]) -> L {
        let mut v = Values::from_start(D::VARIABLES);
        for (name, x) in set {
            let vr = D::VARIABLES.iter().position(|var| var.name == name).unwrap_or_else(|| panic!("{} has no parameter {name}", D::IDENTIFIER));
            v.set_real(vr as u32, *x);
        }
        let s = crate::shell::settings(&v).expect("default settings");
        D::build(&v, s).expect("gains").law
    }

    /// The thesis' gains of `controller` as parameter settings.
    pub fn thesis(controller: &str) -> Vec<(String, f64)> {
        let t: toml::Table = toml::from_str(include_str!("../thesis_gains.toml")).expect("thesis_gains.toml");
        t[controller].as_table().expect("a table per controller").iter().map(|(k, v)| (k.clone(), v.as_float().expect("a number"))).collect()
    }

    pub fn ibc() -> Ibc {
        law_with::<IbcDecl, Ibc>(&[])
    }

    pub fn smc() -> Smc {
        law_with::<SmcDecl, Smc>(&[])
    }

    pub fn dsmc() -> Dsmc {
        law_with::<DsmcDecl, Dsmc>(&[])
    }

    pub fn pid() -> Pid {
        law_with::<PidDecl, Pid>(&[])
    }

    /// SMC with the gains of thesis §3.4.3 (MODEL.md §7.1).
    pub fn smc_thesis() -> Smc {
        law_with::<SmcDecl, Smc>(&thesis("smc"))
    }
}
