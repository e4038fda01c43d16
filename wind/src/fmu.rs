//! The `dryden_wind` FMU (WIND.md §5): the [`Dryden`] generator with its parameters, the
//! vehicle's altitude and velocity as optional inputs, and outputs named like the plant's
//! wind inputs (`wind_vx, ..., wind_r`) so that they connect by name.
//!
//! The generator runs on its own grid `t0 + k T`: a communication step from `t` to `t + h` runs
//! the samples due in it (`floor((t + h - t0)/T) - k`), so any step size works, shorter than T
//! included (the gust holds), at most [`MAX_SAMPLES`] samples per step (a longer step is
//! refused with fmi2Error). With no turbulence (`W20 = 0` or `intensity_scale = 0`) only the
//! mean wind blows. The stability guard's accuracy warning (a ratio above 0.25) is an
//! `fmi2Warning` once, at initialisation; when V_c moves the ratio there later, the step
//! notes it in the log without a warning status (some masters stop at a warning). The
//! convection speed is `V_c = max(|v_vehicle - W_mean|, V_min)` from the
//! inputs (or the constant `airspeed`), held over the step; the filter coefficients follow V_c
//! and the altitude whenever either moved by more than 1% since they were computed (a held,
//! quantised V_c: recomputing the exact discretisation every step would cost a matrix
//! exponential per step). The gust never enters V_c. Outside `[t_on, t_off)` the gust output is
//! 0 but the filters keep running, so a window does not change the series inside it. The mean
//! wind blows towards `mean_heading` (rad from inertial x towards y) and is always on. The
//! turbulence axes are u along the mean-wind heading, v horizontal to its left, w up; the gust
//! rates are reported as body rates (the turbulence frame is taken as the body frame).

use fmi2_export::{Experiment, Model, ModelError, Values, Variable};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::dryden::{Dryden, Mode, Settings};
use crate::scales;

pub mod vars {
    use fmi2_export::Variable as V;
    fmi2_export::variables! {
        MODE = V::parameter("mode", 0.0, "", "Discretisation: 0 = exact (MIL-F-8785C spectra sampled exactly, default), 1 = matlab (Simulink's discrete Dryden block)").integer().range(0.0, 1.0),
        W20 = V::parameter("W20", crate::scales::LIGHT, "m/s", "Mean wind speed at 20 ft (6.1 m) that sets the intensity: sigma_w = 0.1 W20 (used when intensity = 0)").min(0.0),
        INTENSITY = V::parameter("intensity", 0.0, "", "Intensity preset: 0 = use W20, 1 = light (7.7 m/s), 2 = moderate (15.4 m/s), 3 = severe (23.2 m/s)").integer().range(0.0, 3.0),
        INTENSITY_SCALE = V::parameter("intensity_scale", 1.0, "1", "Multiplies every turbulence intensity sigma").min(0.0),
        MEAN_SPEED = V::parameter("mean_speed", 0.0, "m/s", "Mean (steady) wind speed, added to the gust").min(0.0),
        MEAN_HEADING = V::parameter("mean_heading", 0.0, "rad", "Direction the mean wind blows towards, from inertial x towards y; also the turbulence u axis"),
        ALTITUDE_FROM_INPUT = V::parameter("altitude_from_input", 0.0, "", "Take the altitude from the input z (else the parameter altitude)").boolean(),
        ALTITUDE = V::parameter("altitude", 20.0, "m", "Altitude for the scale lengths and intensities (clamped to at least 10 ft; at most 1000 ft)"),
        SPAN = V::parameter("span", vehicle::SPAN, "m", "Vehicle span b of the rate filters, rotor tip to tip (2 l + 2 r_p)").min(0.0),
        SAMPLE_TIME = V::parameter("T", 0.01, "s", "Sample time of the discrete filters (a grid t0 + k T; a communication step runs the samples due in it, at most 100000)").min(0.0),
        SIGN_VARIANT = V::parameter("sign_variant", 0.0, "", "Rate-filter signs: 0 = +q -r (default), 1 = -q +r").integer().range(0.0, 1.0),
        AIRSPEED_MODE = V::parameter("airspeed_mode", 0.0, "", "Convection speed: 0 = max(|v_vehicle - W_mean|, V_min) from the inputs, 1 = the constant airspeed").integer().range(0.0, 1.0),
        AIRSPEED = V::parameter("airspeed", 10.0, "m/s", "Constant convection speed V (airspeed_mode 1); 0 freezes the turbulence").min(0.0),
        V_MIN = V::parameter("V_min", 1.0, "m/s", "Lower bound of the convection speed in airspeed_mode 0 (the frozen field needs V > 0)").min(0.0),
        SEED = V::parameter("seed", 0.0, "", "Seed of the noise generator (xoshiro256++); every noise stream derives from it").integer().min(0.0),
        T_ON = V::parameter("t_on", 0.0, "s", "Start of the active window of the gust"),
        T_OFF = V::parameter("t_off", 1.0e9, "s", "End of the active window of the gust"),
        Z = V::input("z", 20.0, "m", "Vehicle altitude (altitude_from_input)"),
        VX = V::input("vx", 0.0, "m/s", "Vehicle velocity x, inertial (airspeed_mode 0)"),
        VY = V::input("vy", 0.0, "m/s", "Vehicle velocity y, inertial (airspeed_mode 0)"),
        VZ = V::input("vz", 0.0, "m/s", "Vehicle velocity z, inertial (airspeed_mode 0)"),
        WIND_VX = V::output("wind_vx", "m/s", "Wind velocity x, inertial: mean plus gust"),
        WIND_VY = V::output("wind_vy", "m/s", "Wind velocity y, inertial: mean plus gust"),
        WIND_VZ = V::output("wind_vz", "m/s", "Wind velocity z, inertial (up): gust"),
        WIND_P = V::output("wind_p", "rad/s", "Gust angular rate p (body x)"),
        WIND_Q = V::output("wind_q", "rad/s", "Gust angular rate q (body y)"),
        WIND_R = V::output("wind_r", "rad/s", "Gust angular rate r (body z)"),
        GUST_U = V::output("gust_u", "m/s", "Gust along the turbulence u axis (mean-wind heading), 0 outside the window"),
        GUST_V = V::output("gust_v", "m/s", "Gust along the turbulence v axis (horizontal, left of u)"),
        GUST_W = V::output("gust_w", "m/s", "Gust along the turbulence w axis (up)"),
        V_C = V::output("V_c", "m/s", "Convection speed the filters currently use (at initialisation from the inputs' velocity)").initially_depends_on(&[VX, VY, VZ]),
        SIGMA_U = V::output("sigma_u", "m/s", "Longitudinal turbulence intensity sigma_u (= sigma_v)").initially_depends_on(&[Z]),
        SIGMA_W = V::output("sigma_w", "m/s", "Vertical turbulence intensity sigma_w").initially_depends_on(&[Z]),
        L_U = V::output("L_u", "m", "Longitudinal scale length L_u (= L_v)").initially_depends_on(&[Z]),
        L_W = V::output("L_w", "m", "Vertical scale length L_w").initially_depends_on(&[Z]),
    }
}

use vars::*;

/// Samples one `fmi2DoStep` may run (bounded work per call).
pub const MAX_SAMPLES: f64 = 100_000.0;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DrydenWindFmu {
    dryden: Dryden,
    mean: Vector3<f64>,
    heading: f64,
    window: (f64, f64),
    /// Start of the sample grid (s) and the samples run since.
    start: f64,
    samples: u64,
}

/// Convection speed and altitude under the current inputs (WIND.md §4).
fn conditions(v: &Values, mean: &Vector3<f64>) -> (f64, f64) {
    let altitude = if v.bool(ALTITUDE_FROM_INPUT) { v.real(Z) } else { v.real(ALTITUDE) };
    let airspeed =
        if v.int(AIRSPEED_MODE) == 1 { v.real(AIRSPEED) } else { (Vector3::new(v.real(VX), v.real(VY), v.real(VZ)) - mean).norm().max(v.real(V_MIN)) };
    (airspeed, altitude)
}

impl DrydenWindFmu {
    fn follow(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let (airspeed, altitude) = conditions(v, &self.mean);
        let (v0, h0) = (self.dryden.airspeed, self.dryden.altitude);
        let moved = |a: f64, b: f64| (a - b).abs() > 0.01 * b.abs() || (a == 0.0) != (b == 0.0);
        if moved(airspeed, v0) || moved(altitude.max(10.0 * scales::FT), h0.max(10.0 * scales::FT)) {
            for w in self.dryden.retune(airspeed, altitude).map_err(ModelError::new)? {
                v.note(w);
            }
        }
        Ok(())
    }
}

impl Model for DrydenWindFmu {
    const IDENTIFIER: &'static str = "dryden_wind";
    const DESCRIPTION: &'static str =
        "Dryden wind turbulence (MIL-F-8785C, WIND.md): seeded linear and angular gusts, exact or Simulink-discrete filters, mean wind, active window";
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn new(v: &mut Values, experiment: &Experiment) -> Result<Self, ModelError> {
        let w20 = match v.int(INTENSITY) {
            1 => scales::LIGHT,
            2 => scales::MODERATE,
            3 => scales::SEVERE,
            _ => v.real(W20),
        };
        let settings = Settings {
            mode: if v.int(MODE) == 1 { Mode::Matlab } else { Mode::Exact },
            w20,
            intensity_scale: v.real(INTENSITY_SCALE),
            span: v.real(SPAN),
            sample_time: v.real(SAMPLE_TIME),
            sign_q: if v.int(SIGN_VARIANT) == 1 { -1.0 } else { 1.0 },
            seed: v.int(SEED) as u64,
        };
        let heading = v.real(MEAN_HEADING);
        let mean = Vector3::new(heading.cos(), heading.sin(), 0.0) * v.real(MEAN_SPEED);
        let (t_on, t_off) = (v.real(T_ON), v.real(T_OFF));
        if t_off < t_on {
            return Err(ModelError::new(format!("'t_off' ({t_off} s) is before 't_on' ({t_on} s)")));
        }
        let (airspeed, altitude) = conditions(v, &mean);
        let (dryden, warnings) = Dryden::new(settings, airspeed, altitude).map_err(ModelError::new)?;
        for w in warnings {
            v.warn(w);
        }
        Ok(DrydenWindFmu { dryden, mean, heading, window: (t_on, t_off), start: experiment.start, samples: 0 })
    }

    fn outputs(&mut self, t: f64, v: &mut Values) -> Result<(), ModelError> {
        let active = t >= self.window.0 && t < self.window.1;
        let g = if active { self.dryden.gust() } else { Default::default() };
        let (s, c) = self.heading.sin_cos();
        let gust = Vector3::new(c * g.u - s * g.v, s * g.u + c * g.v, g.w);
        v.set_reals(WIND_VX, (self.mean + gust).as_slice());
        v.set_reals(WIND_P, &[g.p, g.q, g.r]);
        v.set_reals(GUST_U, &[g.u, g.v, g.w]);
        let sc = self.dryden.scales;
        v.set_reals(V_C, &[self.dryden.airspeed, sc.sigma_u, sc.sigma_w, sc.l_u, sc.l_w]);
        Ok(())
    }

    /// The stored generator, resumed on this model's settings ([`Dryden::resume`]).
    fn restore(fresh: Self, stored: Self) -> Result<Self, ModelError> {
        let mut m = fresh;
        m.dryden.resume(&stored.dryden).map_err(ModelError::new)?;
        m.samples = stored.samples;
        Ok(m)
    }

    fn step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), ModelError> {
        let ts = self.dryden.settings.sample_time;
        // the samples due by t + h on the grid start + k T (a relative 1e-9 absorbs the
        // master's rounding of t)
        let due = ((t + h - self.start) / ts * (1.0 + 1e-12) + 1e-9).floor();
        let n = due - self.samples as f64;
        if n > MAX_SAMPLES {
            return Err(ModelError::new(format!("communication step {h} s needs {n:.0} samples of T = {ts} s, more than the {MAX_SAMPLES} a step may run")));
        }
        self.follow(v)?;
        for _ in 0..n.max(0.0) as u64 {
            self.dryden.advance();
        }
        self.samples += n.max(0.0) as u64;
        Ok(())
    }
}
