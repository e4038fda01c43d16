//! The obstacles of a controller instance as the study reads them from the parameters a run
//! used: the clearance metric and the obstacle figures both take them from here.

/// An obstacle: centre (m), radius of the obstacle (m) and of its safety
/// sphere (obstacle radius plus eps, m), which the vehicle's body (the swept tube) must not enter.
#[derive(Clone, Copy, Debug)]
pub struct Sphere {
    pub centre: [f64; 3],
    pub radius: f64,
    pub safety: f64,
}

/// The obstacles of a controller instance, from the parameters it ran with
/// (`n_obstacles`, `obstacle_x[i]`, ..., `obstacle_d[i]`, `eps`, `vehicle_d`): the spheres, the
/// vehicle's radius and eps. `None` when it has no obstacles.
pub fn obstacles_from(parameters: &std::collections::BTreeMap<String, f64>, instance: &str) -> Option<(Vec<Sphere>, f64, f64)> {
    let p = |n: &str| parameters.get(&format!("{instance}.{n}")).copied();
    let n = p("n_obstacles")? as usize;
    let eps = p("eps")?;
    let d_q = p("vehicle_d")?;
    let spheres: Vec<Sphere> = (1..=n)
        .filter_map(|i| {
            let d = p(&format!("obstacle_d[{i}]"))?;
            Some(Sphere {
                centre: [p(&format!("obstacle_x[{i}]"))?, p(&format!("obstacle_y[{i}]"))?, p(&format!("obstacle_z[{i}]"))?],
                radius: d / 2.0,
                safety: d / 2.0 + eps,
            })
        })
        .collect();
    (!spheres.is_empty()).then_some((spheres, d_q / 2.0, eps))
}

/// The columns the obstacle plots read (kept in a run's series when the controller has them).
pub const OBSTACLE_COLUMNS: [&str; 9] =
    ["ctrl.clearance", "ctrl.qe_w", "ctrl.qe_x", "ctrl.qe_y", "ctrl.qe_z", "motors.omega[1]", "motors.omega[2]", "motors.omega[3]", "motors.omega[4]"];
