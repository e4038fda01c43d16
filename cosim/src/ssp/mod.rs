//! SSP archives (System Structure and Parameterization, Modelica Association): the closed
//! loop of a compiled [`Plan`](crate::sim::Plan) as one `.ssp` file that other tools run, and
//! an SSP archive (ours or another tool's) as a [`Scenario`](crate::scenario::Scenario) table.
//!
//! **What an export holds** ([`export`]):
//! - `SystemStructure.ssd`: one `ssd:Component` per instance (`source="resources/<file>.fmu"`),
//!   its connectors (every output, and every input that a connection drives) with their types
//!   and units, a parameter binding per instance, every connection, the units (`ssd:Units`,
//!   from the FMUs' UnitDefinitions), the default experiment (start and stop time, and the step
//!   as libcosim's `com.opensimulationplatform` algorithm annotation) and, on the system, the
//!   step as OMSimulator's `org.openmodelica` annotation (`oms:FixedStepMaster`, first: OMSimulator
//!   reads the system's first annotation and refuses any element at the top level but the
//!   system, the units and the default experiment) and then, as the annotation [`ANNOTATION`],
//!   what the SSD has no place for: the step, the stepping order, the seed, the recorded
//!   variables and the application's own keys (the quadrotor study's metrics), as TOML. The
//!   archive is written with the mode 0644;
//! - `resources/*.fmu`: each FMU file once;
//! - `resources/<instance>.ssv`: the instance's parameter values (SSV 1.0), each parameter the
//!   run sets (scenario-wide, per instance, `--set`, the run seed), in the run's order, with
//!   the variable's type (`ssv:Real`, `ssv:Integer`, `ssv:Boolean`). Reals are written so that
//!   they read back bit for bit.
//!
//! **Signals** (the master-driven inputs, `[[input]]`) have no SSP form. An input whose parts
//! are all `constant` is exported as a parameter value of the input (its start value). A
//! time-varying one (`step`, `sine`, `random`: the random value is drawn at export, from the
//! run's seed, exactly as the run draws it) becomes an instance of the `signal` FMU (our own,
//! through the export layer: up to four windowed level-or-sine terms whose sum is the master's
//! sum, evaluated at the same times) connected to the input, named `sig_<instance>_<input>`.
//! A `table` signal is refused with an error naming it (a CSV has no SSP form either; the SSP
//! way is a table FMU, which we do not ship).
//!
//! **What an import reads** ([`import`]): an SSD of version 1.x or 2.0 (the elements below
//! mean the same in both), one top-level `ssd:System` of FMU components,
//! connections between component connectors, parameter bindings on components and on the
//! system (an `.ssv` file in the archive, or inline values; `prefix` honoured), the default
//! experiment, and our annotation when present (on the system, or at the top level as older
//! exports wrote it). The step is the one every step annotation present agrees on: ours,
//! libcosim's `FixedStepAlgorithm baseStepSize` and OMSimulator's `FixedStepMaster stepSize`
//! (steps that differ by more than a millionth are an error naming both); with none, 0.01 s,
//! and the run's warnings say so. The archive gets the same checks as an FMU
//! (no entry may escape the folder or be a link, size and entry caps), and a `source` must be
//! a relative path inside it. What this master does not run is an error naming it: nested
//! systems, non-FMU components, system-level connectors in a connection, parameter mappings,
//! connection transformations, String parameters, a missing stop time.
//!
//! Element names are read without their namespace prefixes (tools write `ssd:`, others a
//! default namespace).

mod export;
mod import;
mod xml;

pub use export::{export, ExportOptions, Exported};
pub use import::{import, Imported};

/// The SSD inside the archive.
pub const SSD: &str = "SystemStructure.ssd";
/// Our annotation's type (reverse domain notation, as SSP asks).
pub const ANNOTATION: &str = "io.github.quadsim.scenario";
/// libcosim's annotation type (its fixed-step algorithm).
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// OMSimulator's annotation type (its master's step, on the system).
pub const OMS_ANNOTATION: &str = "org.openmodelica";
/// The namespace OMSimulator declares for its annotations' elements.
pub const OMS_NAMESPACE: &str = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// Terms one `signal` FMU instance adds (`signal::TERMS`).
pub const SIGNAL_TERMS: usize = 4;
/// "Always" for a `signal` FMU window edge (`signal::ALWAYS`).
pub const SIGNAL_ALWAYS: f64 = 1e300;
/// Keys of a scenario that the SSD itself carries (an import takes them from the SSD, not from
/// our annotation).
pub const STRUCTURAL_KEYS: &[&str] = &["fmu", "connection", "input", "parameters", "start", "stop", "extends", "fmu_dir"];
