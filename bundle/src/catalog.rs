//! Every FMU of the bundle, by model identifier: what `pack`, the modelDescription check and
//! the variable tables iterate over. Adding an FMU means one line here.

use fmi2_export::{xml, Model};

/// What the master needs to know about one of our models (no C symbols involved).
pub struct Entry {
    pub identifier: &'static str,
    pub description: &'static str,
    pub model_description: fn() -> String,
    pub documentation_html: fn() -> String,
    pub markdown_table: fn() -> String,
    /// The declaration the XML is written from.
    pub variables: &'static [fmi2_export::Variable],
}

fn entry<M: Model>() -> Entry {
    Entry {
        identifier: M::IDENTIFIER,
        description: M::DESCRIPTION,
        model_description: xml::model_description::<M>,
        documentation_html: xml::documentation_html::<M>,
        markdown_table: xml::markdown_table::<M>,
        variables: M::VARIABLES,
    }
}

pub fn all() -> Vec<Entry> {
    vec![
        entry::<fmu_plant::quadrotor_fmu::QuadrotorFmu>(),
        entry::<fmu_plant::motors_fmu::MotorsFmu>(),
        entry::<wind::fmu::DrydenWindFmu>(),
        entry::<signal::SignalFmu>(),
        entry::<sensing::fmu::SensorsFmu>(),
        entry::<sensing::estimator_fmu::EstimatorFmu>(),
        entry::<fmu_controllers::cascade_fmus::IbcFmu>(),
        entry::<fmu_controllers::cascade_fmus::SmcFmu>(),
        entry::<fmu_controllers::cascade_fmus::DsmcFmu>(),
        entry::<fmu_controllers::cascade_fmus::PidFmu>(),
        entry::<fmu_controllers::nmpc_fmus::NmpcFmu>(),
        entry::<fmu_controllers::nmpc_fmus::PsmcFmu>(),
        entry::<fmu_controllers::qnmpc_fmu::QnmpcFmu>(),
    ]
}

/// The committed `docs/VARIABLES.md`: every FMU's variable table.
pub fn variables_markdown() -> String {
    let mut s = String::from(
        "# FMU variables\n\nGenerated from the models' declarations by `quadsim variables > docs/VARIABLES.md`; a test fails when this file and the code differ.\n\n",
    );
    for e in all() {
        s.push_str(&(e.markdown_table)());
        s.push('\n');
    }
    s
}
