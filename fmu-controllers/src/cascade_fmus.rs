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
        BETA_X = V::parameter("beta_x", 3.61, "1/s2", "IBC integral gain beta, x (Table 3.1)").min(0.0),
        BETA_Y = V::parameter("beta_y", 3.61, "1/s2", "IBC integral gain beta, y").min(0.0),
        BETA_Z = V::parameter("beta_z", 10.0, "1/s2", "IBC integral gain beta, z").min(0.0),
        BETA_PHI = V::parameter("beta_phi", 180.0, "1/s2", "IBC integral gain beta, roll").min(0.0),
        BETA_THETA = V::parameter("beta_theta", 180.0, "1/s2", "IBC integral gain beta, pitch").min(0.0),
        BETA_PSI = V::parameter("beta_psi", 24.0, "1/s2", "IBC integral gain beta, yaw").min(0.0),
        ALPHA1_X = V::parameter("alpha1_x", 3.35, "1/s", "IBC gain alpha1, x").min(0.0),
        ALPHA1_Y = V::parameter("alpha1_y", 3.35, "1/s", "IBC gain alpha1, y").min(0.0),
        ALPHA1_Z = V::parameter("alpha1_z", 6.0, "1/s", "IBC gain alpha1, z").min(0.0),
        ALPHA1_PHI = V::parameter("alpha1_phi", 27.0, "1/s", "IBC gain alpha1, roll").min(0.0),
        ALPHA1_THETA = V::parameter("alpha1_theta", 27.0, "1/s", "IBC gain alpha1, pitch").min(0.0),
        ALPHA1_PSI = V::parameter("alpha1_psi", 10.0, "1/s", "IBC gain alpha1, yaw").min(0.0),
        ALPHA2_X = V::parameter("alpha2_x", 4.15, "1/s", "IBC gain alpha2, x").min(0.0),
        ALPHA2_Y = V::parameter("alpha2_y", 4.15, "1/s", "IBC gain alpha2, y").min(0.0),
        ALPHA2_Z = V::parameter("alpha2_z", 6.0, "1/s", "IBC gain alpha2, z").min(0.0),
        ALPHA2_PHI = V::parameter("alpha2_phi", 10.0, "1/s", "IBC gain alpha2, roll").min(0.0),
        ALPHA2_THETA = V::parameter("alpha2_theta", 10.0, "1/s", "IBC gain alpha2, pitch").min(0.0),
        ALPHA2_PSI = V::parameter("alpha2_psi", 5.0, "1/s", "IBC gain alpha2, yaw").min(0.0),
        P_X = V::output("p_x", "m.s", "Integral of the x error").feedthrough(),
        P_Y = V::output("p_y", "m.s", "Integral of the y error").feedthrough(),
        P_Z = V::output("p_z", "m.s", "Integral of the z error").feedthrough(),
        P_PHI = V::output("p_phi", "rad.s", "Integral of the roll error").feedthrough(),
        P_THETA = V::output("p_theta", "rad.s", "Integral of the pitch error").feedthrough(),
        P_PSI = V::output("p_psi", "rad.s", "Integral of the yaw error").feedthrough(),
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
        LAMBDA_X = V::parameter("lambda_x", 3.0, "1/s", "SMC surface slope lambda, x (3.4.3)").min(0.0),
        LAMBDA_Y = V::parameter("lambda_y", 3.0, "1/s", "SMC surface slope lambda, y").min(0.0),
        LAMBDA_Z = V::parameter("lambda_z", 4.0, "1/s", "SMC surface slope lambda, z").min(0.0),
        LAMBDA_PHI = V::parameter("lambda_phi", 15.0, "1/s", "SMC surface slope lambda, roll").min(0.0),
        LAMBDA_THETA = V::parameter("lambda_theta", 15.0, "1/s", "SMC surface slope lambda, pitch").min(0.0),
        LAMBDA_PSI = V::parameter("lambda_psi", 3.0, "1/s", "SMC surface slope lambda, yaw").min(0.0),
        KAPPA_X = V::parameter("kappa_x", 0.15, "m/s2", "SMC switching gain kappa, x").min(0.0),
        KAPPA_Y = V::parameter("kappa_y", 0.15, "m/s2", "SMC switching gain kappa, y").min(0.0),
        KAPPA_Z = V::parameter("kappa_z", 0.2, "m/s2", "SMC switching gain kappa, z").min(0.0),
        KAPPA_PHI = V::parameter("kappa_phi", 0.5, "rad/s2", "SMC switching gain kappa, roll").min(0.0),
        KAPPA_THETA = V::parameter("kappa_theta", 0.5, "rad/s2", "SMC switching gain kappa, pitch").min(0.0),
        KAPPA_PSI = V::parameter("kappa_psi", 0.1, "rad/s2", "SMC switching gain kappa, yaw").min(0.0),
        MU_X = V::parameter("mu_x", 1.5, "1/s", "SMC proportional reaching gain mu, x").min(0.0),
        MU_Y = V::parameter("mu_y", 1.5, "1/s", "SMC proportional reaching gain mu, y").min(0.0),
        MU_Z = V::parameter("mu_z", 2.0, "1/s", "SMC proportional reaching gain mu, z").min(0.0),
        MU_PHI = V::parameter("mu_phi", 20.0, "1/s", "SMC proportional reaching gain mu, roll").min(0.0),
        MU_THETA = V::parameter("mu_theta", 20.0, "1/s", "SMC proportional reaching gain mu, pitch").min(0.0),
        MU_PSI = V::parameter("mu_psi", 6.0, "1/s", "SMC proportional reaching gain mu, yaw").min(0.0),
        ETA_POS = V::parameter("eta_pos", 0.05, "m/s", "Boundary layer eta of psign(S) = S/(|S| + eta), position channels").min(0.0),
        ETA_ATT = V::parameter("eta_att", 0.05, "rad/s", "Boundary layer eta, attitude channels").min(0.0),
        S_X = V::output("s_x", "m/s", "Sliding variable S = e' + lambda e, x").feedthrough(),
        S_Y = V::output("s_y", "m/s", "Sliding variable, y").feedthrough(),
        S_Z = V::output("s_z", "m/s", "Sliding variable, z").feedthrough(),
        S_PHI = V::output("s_phi", "rad/s", "Sliding variable, roll").feedthrough(),
        S_THETA = V::output("s_theta", "rad/s", "Sliding variable, pitch").feedthrough(),
        S_PSI = V::output("s_psi", "rad/s", "Sliding variable, yaw").feedthrough(),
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
        LAMBDA_X = V::parameter("lambda_x", 2.5, "1/s", "DSMC surface slope lambda, x (Table 4.1)").min(0.0),
        LAMBDA_Y = V::parameter("lambda_y", 2.5, "1/s", "DSMC surface slope lambda, y").min(0.0),
        LAMBDA_Z = V::parameter("lambda_z", 3.0, "1/s", "DSMC surface slope lambda, z").min(0.0),
        LAMBDA_PHI = V::parameter("lambda_phi", 15.0, "1/s", "DSMC surface slope lambda, roll").min(0.0),
        LAMBDA_THETA = V::parameter("lambda_theta", 15.0, "1/s", "DSMC surface slope lambda, pitch").min(0.0),
        LAMBDA_PSI = V::parameter("lambda_psi", 3.0, "1/s", "DSMC surface slope lambda, yaw").min(0.0),
        MU_X = V::parameter("mu_x", 0.1, "m/s2", "DSMC reaching gain mu, x").min(0.0),
        MU_Y = V::parameter("mu_y", 0.1, "m/s2", "DSMC reaching gain mu, y").min(0.0),
        MU_Z = V::parameter("mu_z", 0.1, "m/s2", "DSMC reaching gain mu, z").min(0.0),
        MU_PHI = V::parameter("mu_phi", 0.5, "rad/s2", "DSMC reaching gain mu, roll").min(0.0),
        MU_THETA = V::parameter("mu_theta", 0.5, "rad/s2", "DSMC reaching gain mu, pitch").min(0.0),
        MU_PSI = V::parameter("mu_psi", 0.15, "rad/s2", "DSMC reaching gain mu, yaw").min(0.0),
        SIGMA_X = V::parameter("sigma_x", 3.0, "1/s", "DSMC proportional reaching rate sigma, x").min(0.0),
        SIGMA_Y = V::parameter("sigma_y", 3.0, "1/s", "DSMC proportional reaching rate sigma, y").min(0.0),
        SIGMA_Z = V::parameter("sigma_z", 4.0, "1/s", "DSMC proportional reaching rate sigma, z").min(0.0),
        SIGMA_PHI = V::parameter("sigma_phi", 20.0, "1/s", "DSMC proportional reaching rate sigma, roll").min(0.0),
        SIGMA_THETA = V::parameter("sigma_theta", 20.0, "1/s", "DSMC proportional reaching rate sigma, pitch").min(0.0),
        SIGMA_PSI = V::parameter("sigma_psi", 5.0, "1/s", "DSMC proportional reaching rate sigma, yaw").min(0.0),
        ETA_POS = V::parameter("eta_pos", 0.05, "m/s", "Boundary layer eta of psign, position channels").min(0.0),
        ETA_ATT = V::parameter("eta_att", 0.05, "rad/s", "Boundary layer eta, attitude channels").min(0.0),
        S_X = V::output("s_x", "m/s", "Sliding variable s = e' + lambda e, x").feedthrough(),
        S_Y = V::output("s_y", "m/s", "Sliding variable, y").feedthrough(),
        S_Z = V::output("s_z", "m/s", "Sliding variable, z").feedthrough(),
        S_PHI = V::output("s_phi", "rad/s", "Sliding variable, roll").feedthrough(),
        S_THETA = V::output("s_theta", "rad/s", "Sliding variable, pitch").feedthrough(),
        S_PSI = V::output("s_psi", "rad/s", "Sliding variable, yaw").feedthrough(),
        BAND_X = V::output("band_x", "m/s", "Quasi-sliding band h mu/(1 - h sigma), x").feedthrough(),
        BAND_Y = V::output("band_y", "m/s", "Quasi-sliding band, y").feedthrough(),
        BAND_Z = V::output("band_z", "m/s", "Quasi-sliding band, z").feedthrough(),
        BAND_PHI = V::output("band_phi", "rad/s", "Quasi-sliding band, roll").feedthrough(),
        BAND_THETA = V::output("band_theta", "rad/s", "Quasi-sliding band, pitch").feedthrough(),
        BAND_PSI = V::output("band_psi", "rad/s", "Quasi-sliding band, yaw").feedthrough(),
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
        KP_X = V::parameter("kp_x", 11.0, "1/s2", "Position P gain, x").min(0.0),
        KP_Y = V::parameter("kp_y", 11.0, "1/s2", "Position P gain, y").min(0.0),
        KP_Z = V::parameter("kp_z", 17.75, "1/s2", "Position P gain, z").min(0.0),
        KI_X = V::parameter("ki_x", 6.0, "1/s3", "Position I gain, x").min(0.0),
        KI_Y = V::parameter("ki_y", 6.0, "1/s3", "Position I gain, y").min(0.0),
        KI_Z = V::parameter("ki_z", 13.1, "1/s3", "Position I gain, z").min(0.0),
        KD_X = V::parameter("kd_x", 6.0, "1/s", "Position D gain (on the velocity error), x").min(0.0),
        KD_Y = V::parameter("kd_y", 6.0, "1/s", "Position D gain, y").min(0.0),
        KD_Z = V::parameter("kd_z", 7.5, "1/s", "Position D gain, z").min(0.0),
        KA_PHI = V::parameter("ka_phi", 12.0, "1/s", "Angle P gain to the rate set-point, roll").min(0.0),
        KA_THETA = V::parameter("ka_theta", 12.0, "1/s", "Angle P gain, pitch").min(0.0),
        KA_PSI = V::parameter("ka_psi", 4.0, "1/s", "Angle P gain, yaw").min(0.0),
        KR_PHI = V::parameter("kr_phi", 40.0, "1/s", "Rate P gain, roll").min(0.0),
        KR_THETA = V::parameter("kr_theta", 40.0, "1/s", "Rate P gain, pitch").min(0.0),
        KR_PSI = V::parameter("kr_psi", 16.0, "1/s", "Rate P gain, yaw").min(0.0),
        KRI_PHI = V::parameter("kri_phi", 2.0, "1/s2", "Rate I gain, roll").min(0.0),
        KRI_THETA = V::parameter("kri_theta", 2.0, "1/s2", "Rate I gain, pitch").min(0.0),
        KRI_PSI = V::parameter("kri_psi", 1.0, "1/s2", "Rate I gain, yaw").min(0.0),
        KRD_PHI = V::parameter("krd_phi", 0.0, "1", "Rate D gain, roll").min(0.0),
        KRD_THETA = V::parameter("krd_theta", 0.0, "1", "Rate D gain, pitch").min(0.0),
        KRD_PSI = V::parameter("krd_psi", 0.0, "1", "Rate D gain, yaw").min(0.0),
        ILIM_X = V::parameter("i_limit_x", 2.0, "m/s2", "Anti-windup: largest integral term, x").min(0.0),
        ILIM_Y = V::parameter("i_limit_y", 2.0, "m/s2", "Anti-windup: largest integral term, y").min(0.0),
        ILIM_Z = V::parameter("i_limit_z", 3.0, "m/s2", "Anti-windup: largest integral term, z").min(0.0),
        ILIM_PHI = V::parameter("i_limit_phi", 5.0, "rad/s2", "Anti-windup: largest integral term, roll").min(0.0),
        ILIM_THETA = V::parameter("i_limit_theta", 5.0, "rad/s2", "Anti-windup: largest integral term, pitch").min(0.0),
        ILIM_PSI = V::parameter("i_limit_psi", 2.0, "rad/s2", "Anti-windup: largest integral term, yaw").min(0.0),
        I_X = V::output("i_x", "m.s", "Integral of the x error").feedthrough(),
        I_Y = V::output("i_y", "m.s", "Integral of the y error").feedthrough(),
        I_Z = V::output("i_z", "m.s", "Integral of the z error").feedthrough(),
        I_PHI = V::output("i_phi", "rad", "Integral of the roll-rate error").feedthrough(),
        I_THETA = V::output("i_theta", "rad", "Integral of the pitch-rate error").feedthrough(),
        I_PSI = V::output("i_psi", "rad", "Integral of the yaw-rate error").feedthrough(),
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
