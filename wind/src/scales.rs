//! MIL-F-8785C low-altitude scale lengths and intensities (WIND.md §1). The empirical
//! formulas take the altitude in feet: `h_ft = max(h / 0.3048, 10)`.
//!
//! ```text
//! L_w = h_ft,  L_u = L_v = h_ft / (0.177 + 0.000823 h_ft)^1.2            (ft)
//! sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h_ft)^0.4
//! ```
//! Above 1000 ft the medium/high-altitude rules apply; they are not implemented and such an
//! altitude is a clear error (a quadrotor below 300 m never needs them).

pub const FT: f64 = 0.3048;
/// Highest supported altitude (m): 1000 ft.
pub const MAX_ALTITUDE: f64 = 1000.0 * FT;

/// Intensity presets: W20, mean wind at 20 ft (m/s).
pub const LIGHT: f64 = 7.7;
pub const MODERATE: f64 = 15.4;
pub const SEVERE: f64 = 23.2;

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Scales {
    /// Scale lengths (m).
    pub l_u: f64,
    pub l_v: f64,
    pub l_w: f64,
    /// Intensities (m/s).
    pub sigma_u: f64,
    pub sigma_v: f64,
    pub sigma_w: f64,
}

pub fn low_altitude(altitude: f64, w20: f64) -> Result<Scales, String> {
    if !(w20 >= 0.0) {
        return Err(format!("'W20' must be >= 0 m/s, got {w20}"));
    }
    if !(altitude <= MAX_ALTITUDE) {
        return Err(format!("altitude {altitude} m is above 1000 ft ({MAX_ALTITUDE} m): the MIL-F-8785C medium/high-altitude model is not implemented"));
    }
    let h_ft = (altitude / FT).max(10.0);
    let k = 0.177 + 0.000823 * h_ft;
    let l_uv = h_ft / k.powf(1.2) * FT;
    let sigma_w = 0.1 * w20;
    let sigma_uv = sigma_w / k.powf(0.4);
    Ok(Scales { l_u: l_uv, l_v: l_uv, l_w: h_ft * FT, sigma_u: sigma_uv, sigma_v: sigma_uv, sigma_w })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn golden_values_at_20_m() {
        let s = low_altitude(20.0, 5.0).unwrap();
        assert!(rel(s.l_u, 116.06) < 1e-4 && rel(s.l_v, 116.06) < 1e-4, "{s:?}");
        assert!(rel(s.l_w, 20.0) < 1e-4);
        assert!(rel(s.sigma_u, 0.89848) < 1e-4 && rel(s.sigma_v, 0.89848) < 1e-4);
        assert!(rel(s.sigma_w, 0.5) < 1e-4);
    }

    #[test]
    fn clamp_at_10_ft_and_limit_at_1000_ft() {
        assert_eq!(low_altitude(0.5, 5.0).unwrap(), low_altitude(10.0 * FT, 5.0).unwrap());
        let top = low_altitude(MAX_ALTITUDE, 5.0).unwrap();
        assert!(rel(top.l_u, MAX_ALTITUDE) < 1e-3 && rel(top.l_w, MAX_ALTITUDE) < 1e-12);
        assert!(rel(top.sigma_u, top.sigma_w) < 1e-3);
        assert!(low_altitude(MAX_ALTITUDE + 1.0, 5.0).unwrap_err().contains("1000 ft"));
        assert!(low_altitude(20.0, -1.0).unwrap_err().contains("W20"));
    }
}
